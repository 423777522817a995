#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "server/handlers/handlers.h"
#include "server/handlers/limits.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"
#include "wire/config_convert.h"
#include "wire/estimate_convert.h"
#include "wire/pose_convert.h"
#include "wire/scan_convert.h"

namespace psoloc {

namespace {

// One admitted LocalizeOnce call; the slot is given back when the body ends.
class LocalizeOnceSlot {
 public:
  explicit LocalizeOnceSlot(std::atomic<size_t>& admitted) : admitted_(admitted) {}
  ~LocalizeOnceSlot() { admitted_.fetch_sub(1); }
  LocalizeOnceSlot(const LocalizeOnceSlot&) = delete;
  LocalizeOnceSlot& operator=(const LocalizeOnceSlot&) = delete;

 private:
  std::atomic<size_t>& admitted_;
};

}  // namespace

// Admission happens here on the gRPC thread, so calls queued for the pool count
// too; the computation itself runs on the worker pool (run_unary).
// A fresh localizer for the map + config gets the first scan (identity delta), then
// the second with the given delta; the anchor of the verified pair is the first pose.
grpc::ServerUnaryReactor* handle_localize_once(ServiceContext& ctx,
                                               grpc::CallbackServerContext* call,
                                               const v1::LocalizeOnceRequest* request,
                                               v1::LocalizeOnceResponse* response) {
  const size_t limit = ctx.limits.max_concurrent_localize_once;
  if (ctx.localize_once_admitted.fetch_add(1) >= limit) {
    ctx.localize_once_admitted.fetch_sub(1);
    return finish_now(call,
                      {grpc::StatusCode::RESOURCE_EXHAUSTED,
                       "too many concurrent LocalizeOnce calls (limit " + std::to_string(limit) +
                           ", --max-concurrent-localize-once); retry later"});
  }
  auto slot = std::make_shared<LocalizeOnceSlot>(ctx.localize_once_admitted);
  return run_unary(ctx.pool, call, [&ctx, request, response, slot]() mutable -> grpc::Status {
    // Given back when the body returns, before the client can see the answer.
    const std::shared_ptr<LocalizeOnceSlot> held = std::move(slot);
    if (Status s = validate_map_name(request->map_name()); !s.ok()) {
      return invalid_argument(s.error());
    }
    if (grpc::Status s = check_scan_limits(request->first(), ctx.limits, "first"); !s.ok()) {
      return s;
    }
    if (grpc::Status s = check_scan_limits(request->second(), ctx.limits, "second"); !s.ok()) {
      return s;
    }
    Result<LocalizerConfig> config = from_proto(request->config());
    if (!config.ok()) return invalid_argument(config.error());
    if (grpc::Status s = check_config_limits(*config, ctx.limits); !s.ok()) return s;
    Result<Scan> first = from_proto(request->first(), 0.0, "first");
    if (!first.ok()) return invalid_argument(first.error());
    Result<Scan> second = from_proto(request->second(), 1.0, "second");
    if (!second.ok()) return invalid_argument(second.error());
    Result<Pose2> delta = from_proto(request->odometry(), "odometry");
    if (!delta.ok()) return invalid_argument(delta.error());

    std::shared_ptr<const v1::Map> map = ctx.maps.get(request->map_name());
    if (map == nullptr) {
      return {grpc::StatusCode::NOT_FOUND, "no map named '" + request->map_name() + "'"};
    }
    const auto start = std::chrono::steady_clock::now();
    spdlog::debug("map={} event=localize_once_start", request->map_name());
    Result<std::shared_ptr<const PreparedMap>> prepared =
        ctx.prepared_maps.get(map, config->distance);
    if (!prepared.ok()) return invalid_argument("cannot build a localizer: " + prepared.error());
    Result<std::unique_ptr<Localizer>> localizer = ctx.localizer_factory(*prepared, *config);
    if (!localizer.ok()) return invalid_argument("cannot build a localizer: " + localizer.error());
    const LocalizationResult a = (*localizer)->process(*first, Pose2());
    const LocalizationResult b = (*localizer)->process(*second, *delta);

    response->set_status(to_proto(b.status));
    if (b.anchor.has_value()) {
      *response->mutable_first_pose() = to_proto(b.anchor->pose);
    } else if (a.has_pose) {
      *response->mutable_first_pose() = to_proto(a.pose);
    }
    if (b.has_pose) *response->mutable_second_pose() = to_proto(b.pose);
    response->set_fitness(b.fitness);
    response->set_repeats(static_cast<uint32_t>(std::max(a.repeats, 0) + std::max(b.repeats, 0)));
    response->set_evaluations(static_cast<uint64_t>(std::max<int64_t>(a.evaluations, 0) +
                                                    std::max<int64_t>(b.evaluations, 0)));
    response->set_compute_ms(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    return grpc::Status::OK;
  });
}

}  // namespace psoloc
