#include "core/common/host_port.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(HostPort, ParsesHostAndPort) {
  Result<HostPort> a = parse_host_port("127.0.0.1:8080", "--http");
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->host, "127.0.0.1");
  EXPECT_EQ(a->port, 8080);
  Result<HostPort> zero = parse_host_port("localhost:0", "--listen");
  ASSERT_TRUE(zero.ok());
  EXPECT_EQ(zero->port, 0);
  Result<HostPort> v6 = parse_host_port("[::1]:65535", "--listen");
  ASSERT_TRUE(v6.ok()) << v6.error();
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->port, 65535);
  EXPECT_EQ(v6->to_string(), "[::1]:65535");
}

TEST(HostPort, OmittedPortTakesTheDefaultOrIsAnError) {
  Result<HostPort> a = parse_host_port("localhost", "--server", kDefaultServerPort);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->to_string(), "localhost:" + std::to_string(kDefaultServerPort));
  Result<HostPort> v6 = parse_host_port("[::1]", "--server", kDefaultServerPort);
  ASSERT_TRUE(v6.ok());
  EXPECT_EQ(v6->port, kDefaultServerPort);
  Result<HostPort> none = parse_host_port("localhost", "--http");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("--http"), std::string::npos) << none.error();
  EXPECT_NE(none.error().find("no port"), std::string::npos) << none.error();
}

TEST(HostPort, RefusesPortsOutsideTheRangeNamingFlagAndAddress) {
  Result<HostPort> big = parse_host_port("127.0.0.1:99999", "--listen", kDefaultServerPort);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error(), "--listen: port '99999' of '127.0.0.1:99999' is out of range 0-65535");
  for (const char* bad : {"127.0.0.1:65536", "127.0.0.1:-1", "127.0.0.1:", "127.0.0.1:80x",
                          "127.0.0.1:+80", "127.0.0.1:4294967377"}) {
    Result<HostPort> r = parse_host_port(bad, "--server", kDefaultServerPort);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().find("--server: port"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(bad), std::string::npos) << r.error();
  }
}

TEST(HostPort, RefusesMalformedAddresses) {
  for (const char* bad : {"", ":50051", "[::1", "[::1]x", "::1:50051", "a b:1", "[]:1"}) {
    Result<HostPort> r = parse_host_port(bad, "--listen", kDefaultServerPort);
    EXPECT_FALSE(r.ok()) << bad;
    if (!r.ok()) {
      EXPECT_EQ(r.error().rfind("--listen: ", 0), 0u) << r.error();
    }
  }
}

TEST(HostPort, WithPortReplacesThePort) {
  EXPECT_EQ(with_port("127.0.0.1:0", 41234), "127.0.0.1:41234");
  EXPECT_EQ(with_port("[::1]:0", 41234), "[::1]:41234");
  EXPECT_EQ(with_port("localhost", 41234), "localhost:41234");
}

}  // namespace
}  // namespace psoloc
