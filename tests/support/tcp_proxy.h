#pragma once

// TcpProxy: a loopback TCP forwarder between a client and a server, so a test can
// cut the network under a live gRPC channel (cut() closes every connection; new
// ones are still accepted, as after a Wi-Fi drop-out).

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"

namespace psoloc::testing {

class TcpProxy {
 public:
  // Listens on 127.0.0.1:0 and forwards to `target` ("127.0.0.1:PORT").
  static Result<std::unique_ptr<TcpProxy>> start(const std::string& target);
  ~TcpProxy();
  TcpProxy(const TcpProxy&) = delete;
  TcpProxy& operator=(const TcpProxy&) = delete;

  const std::string& address() const { return address_; }
  // Closes every open connection (both sides see the connection drop).
  void cut();
  size_t connections_accepted() const;

 private:
  TcpProxy(int listen_fd, int target_port, std::string address);
  void accept_loop();
  void pump(int client_fd, int server_fd);

  const int listen_fd_;
  const int target_port_;
  const std::string address_;
  int wake_[2] = {-1, -1};  // a pipe that stops every poll at destruction
  mutable std::mutex mutex_;
  std::vector<int> open_fds_;
  size_t accepted_ = 0;
  std::vector<std::thread> threads_;
  std::thread acceptor_;
};

}  // namespace psoloc::testing
