#pragma once

// PEM files for TLS (--tls-ca, --tls-cert, --tls-key), checked before they reach
// gRPC: handed a file that is not PEM, gRPC prints raw log lines and fails later
// with "UNAVAILABLE: empty address list". One line naming the file says it instead.

#include <filesystem>
#include <string>

#include "core/common/result.h"

namespace psoloc {

enum class PemKind {
  kCertificate,  // "-----BEGIN CERTIFICATE-----" (a chain or root certificates)
  kPrivateKey,   // "-----BEGIN [RSA |EC |ENCRYPTED ]PRIVATE KEY-----"
};

// The file's text when it holds at least one complete PEM block of `kind`;
// else "--tls-ca: 'ca.txt' holds no PEM certificate (no -----BEGIN CERTIFICATE----- block)".
Result<std::string> read_pem_file(const std::filesystem::path& path, PemKind kind,
                                  const std::string& flag);

// The same check on text already read; `where` prefixes the error.
Status check_pem(const std::string& text, PemKind kind, const std::string& where);

}  // namespace psoloc
