#pragma once

// ServiceContext: what every RPC handler may use. Owned by PsolocServer.

#include <atomic>
#include <boost/asio/any_io_executor.hpp>
#include <cstddef>
#include <mutex>

#include "server/auth/token_auth.h"
#include "server/handlers/stream_registry.h"
#include "server/server_options.h"
#include "server/session/session_manager.h"
#include "server/storage/map_store.h"
#include "server/storage/prepared_map_cache.h"

namespace psoloc {

struct ServiceContext {
  MapStore& maps;
  PreparedMapCache& prepared_maps;  // what sessions and LocalizeOnce build on
  SessionManager& sessions;
  StreamRegistry& streams;
  boost::asio::any_io_executor pool;  // all compute and file I/O runs here
  ServerLimits limits;
  LocalizerFactory localizer_factory;
  TokenAuth auth;
  // Held while CreateSession looks up a map and reserves a session for it, and while
  // DeleteMap checks the map is unused and deletes it: no session can start on a
  // map being deleted.
  std::mutex map_lease_mutex;
  // LocalizeOnce calls admitted and not yet finished (limits.max_concurrent_localize_once).
  std::atomic<size_t> localize_once_admitted{0};
};

}  // namespace psoloc
