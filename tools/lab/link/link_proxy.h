#pragma once

// LinkProxy: a loopback TCP forwarder that plays a robot's Wi-Fi link between a
// client and a server (the kernel here has no netem): every chunk of bytes is held
// for a delay with jitter, the link can stall (nothing moves for a while, bytes
// queue up) and it can be cut (every connection closed; new ones are accepted, as
// after a drop-out). Bytes keep their order: a chunk is never delivered before the
// one read before it, as on a TCP connection whose packets were delayed.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

struct LinkDelay {
  double mean_ms = 0.0;    // added to every chunk, each way
  double jitter_ms = 0.0;  // uniform in [-jitter, +jitter] around the mean, floored at 0
};

class LinkProxy {
 public:
  using Clock = std::chrono::steady_clock;

  // Listens on 127.0.0.1:0 and forwards to `target` ("127.0.0.1:PORT"). `seed`
  // draws the jitter.
  static Result<std::unique_ptr<LinkProxy>> start(const std::string& target, uint64_t seed = 1);
  ~LinkProxy();
  LinkProxy(const LinkProxy&) = delete;
  LinkProxy& operator=(const LinkProxy&) = delete;

  const std::string& address() const { return address_; }

  // Applies to chunks read from now on.
  void set_delay(const LinkDelay& delay);
  // Nothing is delivered either way until now + `duration` (queued bytes then flow
  // at once); connections stay open.
  void stall(std::chrono::milliseconds duration);
  // Closes every open connection (both sides see the connection drop).
  void cut();
  size_t connections_accepted() const;

 private:
  struct Chunk;
  LinkProxy(int listen_fd, int target_port, std::string address, uint64_t seed);
  void accept_loop();
  void pump(int from_fd, int to_fd);
  // When a chunk read now is due (never before the previous chunk's `after`).
  Clock::time_point due_time(Clock::time_point after);
  Clock::time_point stalled_until() const;

  const int listen_fd_;
  const int target_port_;
  const std::string address_;
  int wake_[2] = {-1, -1};  // a pipe that stops every poll at destruction
  mutable std::mutex mutex_;
  LinkDelay delay_;
  std::mt19937_64 jitter_rng_;
  Clock::time_point stalled_until_{};
  std::vector<int> open_fds_;
  size_t accepted_ = 0;
  std::vector<std::thread> threads_;
  std::thread acceptor_;
};

}  // namespace psoloc
