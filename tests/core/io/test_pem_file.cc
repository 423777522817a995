#include "core/io/pem_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace psoloc {
namespace {

const char* const kCertificate =
    "-----BEGIN CERTIFICATE-----\nMIIBszCCAVmgAwIBAgIU\n-----END CERTIFICATE-----\n";

TEST(PemFile, AcceptsTheBlockItExpects) {
  EXPECT_TRUE(check_pem(kCertificate, PemKind::kCertificate, "ca").ok());
  EXPECT_TRUE(check_pem(std::string("subject=CN\n") + kCertificate + kCertificate,
                        PemKind::kCertificate, "ca")
                  .ok());
  for (const char* label :
       {"PRIVATE KEY", "RSA PRIVATE KEY", "EC PRIVATE KEY", "ENCRYPTED PRIVATE KEY"}) {
    const std::string key =
        std::string("-----BEGIN ") + label + "-----\nMIIE\n-----END " + label + "-----\n";
    EXPECT_TRUE(check_pem(key, PemKind::kPrivateKey, "key").ok()) << label;
  }
}

TEST(PemFile, RefusesWhatHoldsNoneNamingTheFile) {
  Status text = check_pem("hello\n", PemKind::kCertificate, "--tls-ca: 'ca.txt'");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error(),
            "--tls-ca: 'ca.txt' holds no PEM certificate (no complete -----BEGIN CERTIFICATE----- "
            "block)");
  // A key where a certificate is expected, and the other way round.
  EXPECT_FALSE(check_pem("-----BEGIN PRIVATE KEY-----\nx\n-----END PRIVATE KEY-----\n",
                         PemKind::kCertificate, "c")
                   .ok());
  EXPECT_FALSE(check_pem(kCertificate, PemKind::kPrivateKey, "k").ok());
  // Truncated: BEGIN without END.
  EXPECT_FALSE(check_pem("-----BEGIN CERTIFICATE-----\nMIIB\n", PemKind::kCertificate, "c").ok());
}

TEST(PemFile, ReadNamesTheFlagAndFile) {
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / "psoloc_pem_not_a_cert.txt";
  {
    std::ofstream out(path);
    out << "not a certificate\n";
  }
  Result<std::string> r = read_pem_file(path, PemKind::kCertificate, "--tls-ca");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("--tls-ca: '" + path.string() + "' holds no PEM certificate", 0), 0u)
      << r.error();
  Result<std::string> missing =
      read_pem_file(path.string() + ".missing", PemKind::kPrivateKey, "--tls-key");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("cannot be read"), std::string::npos) << missing.error();
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace psoloc
