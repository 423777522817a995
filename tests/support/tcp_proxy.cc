#include "tests/support/tcp_proxy.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

namespace psoloc::testing {

namespace {

sockaddr_in loopback(int port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return address;
}

// Writes all of `n` bytes; false when the peer is gone.
bool send_all(int fd, const char* data, size_t n) {
  while (n > 0) {
    const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data += sent;
    n -= static_cast<size_t>(sent);
  }
  return true;
}

}  // namespace

Result<std::unique_ptr<TcpProxy>> TcpProxy::start(const std::string& target) {
  const size_t colon = target.rfind(':');
  if (colon == std::string::npos) return make_error("target '" + target + "' has no port");
  const int target_port = std::atoi(target.c_str() + colon + 1);
  if (target_port <= 0) return make_error("target '" + target + "' has a bad port");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in address = loopback(0);
  socklen_t length = sizeof(address);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(fd, 16) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    const std::string error = std::strerror(errno);
    ::close(fd);
    return make_error("listen on 127.0.0.1:0: " + error);
  }
  std::unique_ptr<TcpProxy> proxy(
      new TcpProxy(fd, target_port, "127.0.0.1:" + std::to_string(ntohs(address.sin_port))));
  if (::pipe2(proxy->wake_, O_CLOEXEC) != 0) return make_error("pipe2 failed");
  proxy->acceptor_ = std::thread([p = proxy.get()] { p->accept_loop(); });
  return proxy;
}

TcpProxy::TcpProxy(int listen_fd, int target_port, std::string address)
    : listen_fd_(listen_fd), target_port_(target_port), address_(std::move(address)) {}

TcpProxy::~TcpProxy() {
  if (wake_[1] >= 0) {
    const char stop = 's';
    (void)::write(wake_[1], &stop, 1);  // never read: every poll sees it from now on
  }
  if (acceptor_.joinable()) acceptor_.join();
  cut();
  std::vector<std::thread> threads;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    threads.swap(threads_);
  }
  for (std::thread& t : threads) t.join();
  ::close(listen_fd_);
  for (int fd : wake_) {
    if (fd >= 0) ::close(fd);
  }
}

void TcpProxy::cut() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int fd : open_fds_) ::shutdown(fd, SHUT_RDWR);  // the pump closes them
}

size_t TcpProxy::connections_accepted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_;
}

void TcpProxy::accept_loop() {
  while (true) {
    std::array<pollfd, 2> fds{{{listen_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}}};
    if (::poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) return;
    if (fds[1].revents != 0) return;
    if ((fds[0].revents & POLLIN) == 0) continue;
    const int client = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in target = loopback(target_port_);
    if (server < 0 ||
        ::connect(server, reinterpret_cast<sockaddr*>(&target), sizeof(target)) != 0) {
      ::close(client);
      if (server >= 0) ::close(server);
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    ++accepted_;
    open_fds_.push_back(client);
    open_fds_.push_back(server);
    threads_.emplace_back([this, client, server] { pump(client, server); });
  }
}

void TcpProxy::pump(int client_fd, int server_fd) {
  std::array<char, size_t{64} * 1024> buffer{};
  bool open = true;
  while (open) {
    std::array<pollfd, 3> fds{
        {{client_fd, POLLIN, 0}, {server_fd, POLLIN, 0}, {wake_[0], POLLIN, 0}}};
    if (::poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) break;
    if (fds[2].revents != 0) break;
    for (int i = 0; i < 2 && open; ++i) {
      if (fds[static_cast<size_t>(i)].revents == 0) continue;
      const int from = i == 0 ? client_fd : server_fd;
      const int to = i == 0 ? server_fd : client_fd;
      const ssize_t n = ::recv(from, buffer.data(), buffer.size(), 0);
      if (n < 0 && errno == EINTR) continue;
      open = n > 0 && send_all(to, buffer.data(), static_cast<size_t>(n));
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (int fd : {client_fd, server_fd}) {
    ::shutdown(fd, SHUT_RDWR);
    ::close(fd);
    open_fds_.erase(std::remove(open_fds_.begin(), open_fds_.end(), fd), open_fds_.end());
  }
}

}  // namespace psoloc::testing
