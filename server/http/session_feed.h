#pragma once

// SessionFeed: the SessionObserver behind the operator's view. It gives each new
// session a LiveSession as its tap and lets the HTTP side find them by id. A closed
// session leaves the feed (its viewers keep their LiveSession until they end).

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "server/http/live_session.h"
#include "server/session/session_tap.h"

namespace psoloc {

class SessionFeed final : public SessionObserver {
 public:
  explicit SessionFeed(ServerMetrics* metrics) : metrics_(metrics) {}

  std::shared_ptr<SessionTap> open(const std::string& session_id, const std::string& map_name,
                                   const LocalizerConfig& config) override;

  // nullptr when unknown or closed.
  std::shared_ptr<LiveSession> find(const std::string& session_id);

 private:
  void prune_locked();

  ServerMetrics* const metrics_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<LiveSession>> sessions_;
};

}  // namespace psoloc
