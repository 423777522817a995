#include "server/session/session_manager.h"

#include <algorithm>
#include <chrono>

#include <spdlog/spdlog.h>

#include "server/session/session_id.h"

namespace psoloc {

SessionManager::SessionManager(boost::asio::any_io_executor pool, SessionManagerOptions options)
    : pool_(std::move(pool)), options_(std::move(options)), timer_(pool_) {}

SessionManager::~SessionManager() {
  try {
    stop(grpc::Status(grpc::StatusCode::CANCELLED, "server stopped"));
  } catch (const std::exception& error) {  // a destructor must not throw
    spdlog::error("session manager: stopping failed: {}", error.what());
  }
}

grpc::Status SessionManager::reserve(const std::string& map_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) return {grpc::StatusCode::UNAVAILABLE, "server is shutting down"};
  if (sessions_.size() + reserved_ >= options_.max_sessions) {
    return {grpc::StatusCode::RESOURCE_EXHAUSTED,
            "too many sessions: " + std::to_string(options_.max_sessions) +
                " are open (--max-sessions); close one first"};
  }
  ++reserved_;
  ++map_users_[map_name];
  return grpc::Status::OK;
}

void SessionManager::cancel(const std::string& map_name) {
  std::lock_guard<std::mutex> lock(mutex_);
  --reserved_;
  if (--map_users_[map_name] <= 0) map_users_.erase(map_name);
}

std::shared_ptr<Session> SessionManager::commit(const std::string& map_name,
                                                const LocalizerConfig& config,
                                                std::unique_ptr<Localizer> localizer,
                                                const std::string& preset) {
  std::lock_guard<std::mutex> lock(mutex_);
  --reserved_;
  std::string id = make_session_id();
  while (sessions_.count(id) != 0) id = make_session_id();
  std::shared_ptr<SessionTap> tap =
      options_.observer != nullptr ? options_.observer->open(id, map_name, config) : nullptr;
  auto session = std::make_shared<Session>(id, map_name, config, std::move(localizer), pool_,
                                           std::move(tap), preset);
  if (stopped_) {
    if (--map_users_[map_name] <= 0) map_users_.erase(map_name);
    session->close(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
    return session;
  }
  sessions_.emplace(id, session);
  spdlog::info("session={} event=create map={} open_sessions={}", id, map_name, sessions_.size());
  return session;
}

std::shared_ptr<Session> SessionManager::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = sessions_.find(id);
  return it == sessions_.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<Session>> SessionManager::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::shared_ptr<Session>> out;
  out.reserve(sessions_.size());
  for (const auto& [id, session] : sessions_) out.push_back(session);
  return out;
}

std::shared_ptr<Session> SessionManager::close(const std::string& id, const grpc::Status& reason) {
  std::shared_ptr<Session> session;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = sessions_.find(id);
    if (it == sessions_.end()) return nullptr;
    session = it->second;
    sessions_.erase(it);
    if (--map_users_[session->map_name()] <= 0) map_users_.erase(session->map_name());
  }
  session->close(reason);
  return session;
}

bool SessionManager::map_in_use(const std::string& map_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_users_.count(map_name) != 0;
}

size_t SessionManager::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.size();
}

void SessionManager::start_expiry() {
  if (options_.idle_timeout_s <= 0.0) return;
  schedule_sweep();
}

void SessionManager::schedule_sweep() {
  // A quarter of the timeout, between 10 ms and 1 s: expiry is late by at most that.
  const double period_s = std::clamp(options_.idle_timeout_s / 4.0, 0.01, 1.0);
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopped_) return;
  timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(period_s)));
  timer_.async_wait([this, state = sweep_state_](const boost::system::error_code& ec) {
    if (ec) return;  // cancelled by stop()
    {
      std::lock_guard<std::mutex> state_lock(state->mutex);
      if (state->stopped) return;  // fired before stop(): the manager may be gone
      state->running = true;
    }
    expire_idle();
    schedule_sweep();
    {
      std::lock_guard<std::mutex> state_lock(state->mutex);
      state->running = false;
    }
    state->finished.notify_all();
  });
}

size_t SessionManager::expire_idle() {
  if (options_.idle_timeout_s <= 0.0) return 0;
  std::vector<std::string> expired;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Session::Clock::now();
    for (const auto& [id, session] : sessions_) {
      if (!session->attached() && session->idle_seconds(now) >= options_.idle_timeout_s) {
        expired.push_back(id);
      }
    }
  }
  for (const std::string& id : expired) {
    spdlog::info("session={} event=expire idle_timeout_s={}", id, options_.idle_timeout_s);
    close(id, grpc::Status(grpc::StatusCode::NOT_FOUND, "session " + id + " expired"));
  }
  return expired.size();
}

void SessionManager::stop(const grpc::Status& reason) {
  std::map<std::string, std::shared_ptr<Session>> sessions;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    timer_.cancel();
    sessions.swap(sessions_);
    map_users_.clear();
  }
  {
    std::unique_lock<std::mutex> state_lock(sweep_state_->mutex);
    sweep_state_->stopped = true;
    sweep_state_->finished.wait(state_lock, [this] { return !sweep_state_->running; });
  }
  for (auto& [id, session] : sessions) session->close(reason);
}

}  // namespace psoloc
