#include "server/handlers/handlers.h"
#include "server/handlers/limits.h"
#include "server/handlers/session_convert.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"
#include "wire/config_convert.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_create_session(ServiceContext& ctx,
                                                grpc::CallbackServerContext* call,
                                                const v1::CreateSessionRequest* request,
                                                v1::CreateSessionResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, request, response]() -> grpc::Status {
    const std::string& map_name = request->map_name();
    if (Status s = validate_map_name(map_name); !s.ok()) return invalid_argument(s.error());
    Result<LocalizerConfig> config = from_proto(request->config());
    if (!config.ok()) return invalid_argument(config.error());
    if (grpc::Status s = check_config_limits(*config, ctx.limits); !s.ok()) return s;

    std::shared_ptr<const v1::Map> map;
    {
      // The reservation marks the map in use, so DeleteMap refuses from here on.
      std::lock_guard<std::mutex> lease(ctx.map_lease_mutex);
      map = ctx.maps.get(map_name);
      if (map == nullptr) return {grpc::StatusCode::NOT_FOUND, "no map named '" + map_name + "'"};
      if (grpc::Status s = ctx.sessions.reserve(map_name); !s.ok()) return s;
    }
    // Shared with every session on this map: built by the first one only.
    Result<std::shared_ptr<const PreparedMap>> prepared =
        ctx.prepared_maps.get(map, config->distance);
    Result<std::unique_ptr<Localizer>> localizer =
        prepared.ok() ? ctx.localizer_factory(*prepared, *config)
                      : Result<std::unique_ptr<Localizer>>(make_error(prepared.error()));
    if (!localizer.ok()) {
      ctx.sessions.cancel(map_name);
      return invalid_argument("cannot build a localizer for map '" + map_name +
                              "': " + localizer.error());
    }
    std::shared_ptr<Session> session = ctx.sessions.commit(
        map_name, *config, std::move(localizer).value(),
        request->config().preset().empty() ? "default" : request->config().preset());
    if (session->closed()) return {grpc::StatusCode::UNAVAILABLE, "server is shutting down"};
    *response->mutable_session() = to_proto(session->info());
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
