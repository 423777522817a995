#include "server/http/session_feed.h"

namespace psoloc {

std::shared_ptr<SessionTap> SessionFeed::open(const std::string& session_id,
                                              const std::string& map_name,
                                              const LocalizerConfig& /*config*/) {
  auto live = std::make_shared<LiveSession>(session_id, map_name, metrics_);
  std::lock_guard<std::mutex> lock(mutex_);
  prune_locked();
  sessions_[session_id] = live;
  return live;
}

std::shared_ptr<LiveSession> SessionFeed::find(const std::string& session_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  prune_locked();
  auto it = sessions_.find(session_id);
  return it == sessions_.end() ? nullptr : it->second;
}

void SessionFeed::prune_locked() {
  std::erase_if(sessions_, [](const auto& entry) { return entry.second->is_closed(); });
}

}  // namespace psoloc
