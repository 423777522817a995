#pragma once

// StreamRegistry: the live Localize streams, so shutdown can finish them all
// (attached to a session or not). A stream is removed when its call ends.

#include <map>
#include <memory>
#include <mutex>

#include "server/session/estimate_sink.h"

namespace psoloc {

class StreamRegistry {
 public:
  // False once stopped: the stream should finish with UNAVAILABLE.
  bool add(std::shared_ptr<EstimateSink> stream) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return false;
    streams_[stream.get()] = std::move(stream);
    return true;
  }
  // Releases the registry's reference (maybe the last one).
  void remove(const EstimateSink* stream) {
    std::shared_ptr<EstimateSink> released;
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = streams_.find(stream);
    if (it == streams_.end()) return;
    released = std::move(it->second);
    streams_.erase(it);
  }
  void finish_all(const grpc::Status& status) {
    std::map<const EstimateSink*, std::shared_ptr<EstimateSink>> streams;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopped_ = true;
      streams = streams_;
    }
    for (auto& [key, stream] : streams) stream->finish(status);
  }
  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return streams_.size();
  }

 private:
  mutable std::mutex mutex_;
  bool stopped_ = false;
  std::map<const EstimateSink*, std::shared_ptr<EstimateSink>> streams_;
};

}  // namespace psoloc
