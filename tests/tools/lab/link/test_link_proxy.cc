// LinkProxy against a tiny echo server on loopback: bytes arrive in order and
// whole, a delay holds them, a stall holds them longer, a cut closes the
// connection and a new one is accepted.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "tools/lab/link/link_proxy.h"

namespace psoloc {
namespace {

using Clock = std::chrono::steady_clock;

// Echoes every byte back on each accepted connection, until destroyed.
class EchoServer {
 public:
  EchoServer() {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof(address);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    EXPECT_EQ(::listen(fd_, 8), 0);
    EXPECT_EQ(::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length), 0);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] {
      while (true) {
        const int client = ::accept(fd_, nullptr, nullptr);
        if (client < 0) return;
        std::thread([client] {
          char buffer[4096];
          ssize_t n = 0;
          while ((n = ::recv(client, buffer, sizeof(buffer), 0)) > 0) {
            if (::send(client, buffer, static_cast<size_t>(n), MSG_NOSIGNAL) != n) break;
          }
          ::close(client);
        }).detach();
      }
    });
  }
  ~EchoServer() {
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
    thread_.join();
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::thread thread_;
};

int connect_to(const std::string& address) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in target{};
  target.sin_family = AF_INET;
  target.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  target.sin_port = htons(static_cast<uint16_t>(std::stoi(address.substr(address.rfind(':') + 1))));
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&target), sizeof(target)), 0);
  return fd;
}

// Sends `text` and reads its echo; "" when the connection closed first.
std::string round_trip(int fd, const std::string& text) {
  if (::send(fd, text.data(), text.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(text.size())) {
    return "";
  }
  std::string echoed;
  char buffer[4096];
  while (echoed.size() < text.size()) {
    const ssize_t n = ::recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) return "";
    echoed.append(buffer, static_cast<size_t>(n));
  }
  return echoed;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(LinkProxy, ForwardsBytesInOrder) {
  EchoServer echo;
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(echo.address());
  ASSERT_TRUE(proxy.ok()) << proxy.error();
  (*proxy)->set_delay({2.0, 2.0});  // jitter must not reorder chunks
  const int fd = connect_to((*proxy)->address());
  std::string text;
  for (int i = 0; i < 2000; ++i) text += std::to_string(i) + ",";
  EXPECT_EQ(round_trip(fd, text), text);
  ::close(fd);
}

TEST(LinkProxy, DelayHoldsEveryChunkEachWay) {
  EchoServer echo;
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(echo.address());
  ASSERT_TRUE(proxy.ok()) << proxy.error();
  (*proxy)->set_delay({100.0, 0.0});
  const int fd = connect_to((*proxy)->address());
  const Clock::time_point start = Clock::now();
  EXPECT_EQ(round_trip(fd, "ping"), "ping");
  // Delayed on the way in and on the way back; a lower bound only (never early).
  EXPECT_GE(seconds_since(start), 0.2);
  ::close(fd);
}

TEST(LinkProxy, StallHoldsBytesUntilItEnds) {
  EchoServer echo;
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(echo.address());
  ASSERT_TRUE(proxy.ok()) << proxy.error();
  const int fd = connect_to((*proxy)->address());
  EXPECT_EQ(round_trip(fd, "before"), "before");
  const Clock::time_point start = Clock::now();
  (*proxy)->stall(std::chrono::milliseconds(500));
  EXPECT_EQ(round_trip(fd, "during"), "during");
  EXPECT_GE(seconds_since(start), 0.5);
  ::close(fd);
}

TEST(LinkProxy, CutClosesConnectionsAndNewOnesAreAccepted) {
  EchoServer echo;
  Result<std::unique_ptr<LinkProxy>> proxy = LinkProxy::start(echo.address());
  ASSERT_TRUE(proxy.ok()) << proxy.error();
  const int first = connect_to((*proxy)->address());
  EXPECT_EQ(round_trip(first, "one"), "one");
  (*proxy)->cut();
  EXPECT_EQ(round_trip(first, "lost"), "");
  ::close(first);
  const int second = connect_to((*proxy)->address());
  EXPECT_EQ(round_trip(second, "two"), "two");
  ::close(second);
  EXPECT_EQ((*proxy)->connections_accepted(), 2u);
}

TEST(LinkProxy, RefusesATargetWithoutAPort) {
  EXPECT_FALSE(LinkProxy::start("127.0.0.1").ok());
  EXPECT_FALSE(LinkProxy::start("127.0.0.1:zero").ok());
}

}  // namespace
}  // namespace psoloc
