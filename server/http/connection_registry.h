#pragma once

// ConnectionRegistry: the HTTP port's open connections and WebSocket viewers, so the
// limits (HttpOptions::max_connections, max_viewers) hold and shutdown can close
// them all. Thread-safe: a viewer's last reference may drop on a localization thread.

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace psoloc {

// Something the registry can close: posts the close to its own executor.
class Closable {
 public:
  virtual ~Closable() = default;
  virtual void close() = 0;
};

class ConnectionRegistry {
 public:
  ConnectionRegistry(size_t max_connections, size_t max_viewers)
      : max_connections_(max_connections), max_viewers_(max_viewers) {}

  // False (and nothing registered) when the limit is reached.
  bool add(const std::shared_ptr<Closable>& entry, bool viewer) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_ || entries_.size() >= max_connections_) return false;
    if (viewer && viewers_ >= max_viewers_) return false;
    entries_[entry.get()] = {entry, viewer};
    if (viewer) ++viewers_;
    return true;
  }
  void remove(const Closable* entry) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entries_.find(entry);
    if (it == entries_.end()) return;
    if (it->second.viewer) --viewers_;
    entries_.erase(it);
  }
  // A viewer slot is free now (the caller then upgrades and add()s).
  bool viewer_slot_free() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return viewers_ < max_viewers_;
  }
  // Closes everything and refuses new entries.
  void close_all() {
    std::vector<std::shared_ptr<Closable>> open;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopped_ = true;
      for (auto& [key, entry] : entries_) {
        if (auto locked = entry.weak.lock()) open.push_back(std::move(locked));
      }
    }
    for (auto& entry : open) entry->close();
  }
  size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
  }

 private:
  struct Entry {
    std::weak_ptr<Closable> weak;
    bool viewer = false;
  };
  const size_t max_connections_;
  const size_t max_viewers_;
  mutable std::mutex mutex_;
  bool stopped_ = false;
  std::map<const Closable*, Entry> entries_;
  size_t viewers_ = 0;
};

}  // namespace psoloc
