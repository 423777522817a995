#include <spdlog/spdlog.h>

#include "server/handlers/handlers.h"
#include "server/handlers/unary.h"
#include "server/session/session.h"
#include "server/session/session_manager.h"
#include "server/storage/map_name.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_delete_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                            const v1::DeleteMapRequest* request,
                                            v1::DeleteMapResponse* /*response*/) {
  return run_unary(ctx.pool, call, [&ctx, request]() -> grpc::Status {
    const std::string& name = request->name();
    if (Status s = validate_map_name(name); !s.ok()) return invalid_argument(s.error());
    std::lock_guard<std::mutex> lease(ctx.map_lease_mutex);
    if (ctx.sessions.map_in_use(name)) {
      // Name the blockers, so the user can close them (`psoloc session close ID`).
      std::string ids;
      for (const std::shared_ptr<Session>& session : ctx.sessions.list()) {
        if (session->map_name() != name) continue;
        ids += (ids.empty() ? "" : ", ") + session->id();
      }
      return {grpc::StatusCode::FAILED_PRECONDITION,
              "map '" + name + "' is used by open session" +
                  (ids.empty() ? std::string(" (being created)")
                               : (ids.find(',') != std::string::npos ? "s " : " ") + ids) +
                  (ids.find(',') != std::string::npos ? "; close them" : "; close it") +
                  " first (psoloc session close ID)"};
    }
    Result<bool> removed = ctx.maps.remove(name);
    if (!removed.ok()) return {grpc::StatusCode::INTERNAL, removed.error()};
    if (!*removed) return {grpc::StatusCode::NOT_FOUND, "no map named '" + name + "'"};
    ctx.prepared_maps.purge();  // its prepared map, unless a call still holds the map
    spdlog::info("map={} event=delete", name);
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
