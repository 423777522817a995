#pragma once

// A recording EstimateSink for the session tests: acknowledges each estimate at once.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "server/session/session.h"

namespace psoloc::testing {

class RecordingSink : public EstimateSink {
 public:
  void bind(const std::shared_ptr<Session>& session) { session_ = session; }
  bool deliver(const Estimate& estimate) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      estimates_.push_back(estimate);
      changed_.notify_all();
    }
    if (auto session = session_.lock()) session->delivered(true);
    return true;
  }
  void finish(const grpc::Status& status) override {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = status;
    changed_.notify_all();
  }
  bool wait_for(size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, std::chrono::seconds(20),
                             [&] { return estimates_.size() >= n; });
  }
  std::vector<Estimate> estimates() {
    std::lock_guard<std::mutex> lock(mutex_);
    return estimates_;
  }
  std::optional<grpc::Status> finished() {
    std::lock_guard<std::mutex> lock(mutex_);
    return finished_;
  }

 private:
  std::weak_ptr<Session> session_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Estimate> estimates_;
  std::optional<grpc::Status> finished_;
};

// Blocks until the session has no scan computing or pending (or 20 s pass).
inline bool wait_until_idle(Session& session) {
  std::mutex mutex;
  std::condition_variable cv;
  bool idle = false;
  session.when_idle([&] {
    std::lock_guard<std::mutex> lock(mutex);
    idle = true;
    cv.notify_all();
  });
  std::unique_lock<std::mutex> lock(mutex);
  return cv.wait_for(lock, std::chrono::seconds(20), [&] { return idle; });
}

}  // namespace psoloc::testing
