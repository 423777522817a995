#pragma once

// SessionManager: the open sessions. Create (in two steps, so a map cannot be
// deleted while a session for it is being built), get, list, close, a cap on open
// sessions, and idle expiry: a session with no stream attached and no activity for
// idle_timeout_s is closed by a periodic steady_timer sweep. A closed or expired
// session releases its localizer, its stream and its map reference.

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <grpcpp/support/status.h>

#include "server/session/session.h"

namespace psoloc {

struct SessionManagerOptions {
  size_t max_sessions = 64;       // open (and being created) sessions
  double idle_timeout_s = 300.0;  // s without a stream or a scan; 0 = never expire
  // Taps every new session (the operator's view and metrics); null: nobody watches.
  std::shared_ptr<SessionObserver> observer;
};

class SessionManager {
 public:
  SessionManager(boost::asio::any_io_executor pool, SessionManagerOptions options);
  ~SessionManager();
  SessionManager(const SessionManager&) = delete;
  SessionManager& operator=(const SessionManager&) = delete;

  // Step 1: takes a slot and marks the map in use. RESOURCE_EXHAUSTED at
  // max_sessions, UNAVAILABLE after stop(). Follow with commit() or cancel().
  grpc::Status reserve(const std::string& map_name);
  // `preset` is the name the client asked for (the close summary logs it).
  std::shared_ptr<Session> commit(const std::string& map_name, const LocalizerConfig& config,
                                  std::unique_ptr<Localizer> localizer,
                                  const std::string& preset = "default");
  void cancel(const std::string& map_name);

  std::shared_ptr<Session> get(const std::string& id) const;  // nullptr when unknown
  std::vector<std::shared_ptr<Session>> list() const;
  // Removes and closes; nullptr when unknown.
  std::shared_ptr<Session> close(const std::string& id, const grpc::Status& reason);
  bool map_in_use(const std::string& map_name) const;
  size_t size() const;

  void start_expiry();
  // Closes expired sessions now (the timer calls this); returns how many.
  size_t expire_idle();
  // Refuses new sessions and closes every open one (streams finish with `reason`).
  void stop(const grpc::Status& reason);

 private:
  // The sweep's handler runs on a pool thread, possibly while stop() or the
  // destructor runs, and a timer that fired just before cancel() still calls it:
  // it reaches the manager only after checking this state, which it co-owns, and
  // stop() waits until no sweep is running.
  struct SweepState {
    std::mutex mutex;
    std::condition_variable finished;
    bool stopped = false;
    bool running = false;
  };
  void schedule_sweep();

  boost::asio::any_io_executor pool_;
  const SessionManagerOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Session>> sessions_;
  std::map<std::string, int> map_users_;  // map name -> sessions (incl. reserved)
  size_t reserved_ = 0;
  bool stopped_ = false;
  boost::asio::steady_timer timer_;
  std::shared_ptr<SweepState> sweep_state_ = std::make_shared<SweepState>();
};

}  // namespace psoloc
