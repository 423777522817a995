#include "tools/lab/link/link_proxy.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <deque>

namespace psoloc {

namespace {

// Bytes queued in one direction before the proxy stops reading: the sender then
// feels backpressure, as behind a stalled radio link, instead of the proxy
// buffering without bound.
constexpr size_t kMaxQueuedBytes = size_t{16} << 20;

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

// One proxied connection: the client's socket and the one to the server. The two
// pumps share it; the last one to finish closes both sockets.
struct Connection {
  int client_fd;
  int server_fd;
  std::atomic<int> pumps{2};
};

}  // namespace

struct LinkProxy::Chunk {
  Clock::time_point due;
  std::string bytes;
};

Result<std::unique_ptr<LinkProxy>> LinkProxy::start(const std::string& target, uint64_t seed) {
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
  std::unique_ptr<LinkProxy> proxy(
      new LinkProxy(fd, target_port, "127.0.0.1:" + std::to_string(ntohs(address.sin_port)), seed));
  if (::pipe2(proxy->wake_, O_CLOEXEC) != 0) return make_error("pipe2 failed");
  proxy->acceptor_ = std::thread([p = proxy.get()] { p->accept_loop(); });
  return proxy;
}

LinkProxy::LinkProxy(int listen_fd, int target_port, std::string address, uint64_t seed)
    : listen_fd_(listen_fd),
      target_port_(target_port),
      address_(std::move(address)),
      jitter_rng_(seed) {}

LinkProxy::~LinkProxy() {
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

void LinkProxy::set_delay(const LinkDelay& delay) {
  std::lock_guard<std::mutex> lock(mutex_);
  delay_ = delay;
}

void LinkProxy::stall(std::chrono::milliseconds duration) {
  std::lock_guard<std::mutex> lock(mutex_);
  stalled_until_ = std::max(stalled_until_, Clock::now() + duration);
}

void LinkProxy::cut() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int fd : open_fds_) ::shutdown(fd, SHUT_RDWR);  // the pumps close them
}

size_t LinkProxy::connections_accepted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_;
}

LinkProxy::Clock::time_point LinkProxy::due_time(Clock::time_point after) {
  std::lock_guard<std::mutex> lock(mutex_);
  double delay_ms = delay_.mean_ms;
  if (delay_.jitter_ms > 0.0) {
    std::uniform_real_distribution<double> jitter(-delay_.jitter_ms, delay_.jitter_ms);
    delay_ms += jitter(jitter_rng_);
  }
  const auto due =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double, std::milli>(std::max(0.0, delay_ms)));
  return std::max(due, after);
}

LinkProxy::Clock::time_point LinkProxy::stalled_until() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stalled_until_;
}

void LinkProxy::accept_loop() {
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
    auto connection = std::make_shared<Connection>();
    connection->client_fd = client;
    connection->server_fd = server;
    std::lock_guard<std::mutex> lock(mutex_);
    ++accepted_;
    open_fds_.push_back(client);
    open_fds_.push_back(server);
    for (const bool upstream : {true, false}) {
      threads_.emplace_back([this, connection, upstream] {
        pump(upstream ? connection->client_fd : connection->server_fd,
             upstream ? connection->server_fd : connection->client_fd);
        if (--connection->pumps > 0) return;
        std::lock_guard<std::mutex> fds_lock(mutex_);
        for (int fd : {connection->client_fd, connection->server_fd}) {
          ::close(fd);
          open_fds_.erase(std::remove(open_fds_.begin(), open_fds_.end(), fd), open_fds_.end());
        }
      });
    }
  }
}

// One direction of one connection: reads chunks as they come, delivers each when
// its delay has passed and no stall holds the link.
void LinkProxy::pump(int from_fd, int to_fd) {
  std::array<char, size_t{64} * 1024> buffer{};
  std::deque<Chunk> queue;
  size_t queued_bytes = 0;
  Clock::time_point last_due{};
  bool source_open = true;
  while (source_open || !queue.empty()) {
    const Clock::time_point now = Clock::now();
    bool delivered_all_due = true;
    while (!queue.empty()) {
      const Clock::time_point release = std::max(queue.front().due, stalled_until());
      if (release > now) break;
      if (!send_all(to_fd, queue.front().bytes.data(), queue.front().bytes.size())) {
        delivered_all_due = false;
        break;
      }
      queued_bytes -= queue.front().bytes.size();
      queue.pop_front();
    }
    if (!delivered_all_due) break;  // the destination is gone
    if (!source_open && queue.empty()) break;
    int timeout_ms = -1;
    if (!queue.empty()) {
      const Clock::time_point release = std::max(queue.front().due, stalled_until());
      timeout_ms = static_cast<int>(
          std::chrono::ceil<std::chrono::milliseconds>(release - Clock::now()).count());
      timeout_ms = std::max(timeout_ms, 0);
    }
    const bool can_read = source_open && queued_bytes < kMaxQueuedBytes;
    std::array<pollfd, 2> fds{{{can_read ? from_fd : -1, POLLIN, 0}, {wake_[0], POLLIN, 0}}};
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) break;
    if (fds[1].revents != 0) break;
    if (can_read && fds[0].revents != 0) {
      const ssize_t n = ::recv(from_fd, buffer.data(), buffer.size(), 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        source_open = false;  // deliver what is queued, then close
        continue;
      }
      last_due = due_time(last_due);
      queue.push_back({last_due, std::string(buffer.data(), static_cast<size_t>(n))});
      queued_bytes += static_cast<size_t>(n);
    }
  }
  // Ends the other direction too: a connection is cut as a whole.
  ::shutdown(from_fd, SHUT_RDWR);
  ::shutdown(to_fd, SHUT_RDWR);
}

}  // namespace psoloc
