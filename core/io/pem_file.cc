#include "core/io/pem_file.h"

#include <fstream>
#include <sstream>

namespace psoloc {

Status check_pem(const std::string& text, PemKind kind, const std::string& where) {
  const bool certificate = kind == PemKind::kCertificate;
  const char* what = certificate ? "certificate" : "private key";
  // Labels per RFC 7468: CERTIFICATE; PRIVATE KEY, ENCRYPTED PRIVATE KEY, and
  // OpenSSL's traditional RSA/EC PRIVATE KEY.
  size_t search = 0;
  while (true) {
    const size_t begin = text.find("-----BEGIN ", search);
    if (begin == std::string::npos) break;
    const size_t label_start = begin + 11;
    const size_t label_end = text.find("-----", label_start);
    if (label_end == std::string::npos) break;
    const std::string label = text.substr(label_start, label_end - label_start);
    const bool matches = certificate ? label == "CERTIFICATE"
                                     : label.size() >= 11 &&
                                           label.compare(label.size() - 11, 11, "PRIVATE KEY") == 0;
    if (matches && text.find("-----END " + label + "-----", label_end) != std::string::npos) {
      return Status::Ok();
    }
    search = label_end + 5;
  }
  return make_error(where + " holds no PEM " + what + " (no complete -----BEGIN " +
                    (certificate ? "CERTIFICATE" : "PRIVATE KEY") + "----- block)");
}

Result<std::string> read_pem_file(const std::filesystem::path& path, PemKind kind,
                                  const std::string& flag) {
  const std::string where = flag + ": '" + path.string() + "'";
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(where + " cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  if (Status s = check_pem(text.str(), kind, where); !s.ok()) return make_error(s.error());
  return text.str();
}

}  // namespace psoloc
