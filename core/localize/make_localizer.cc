#include "core/localize/make_localizer.h"

#include "core/config/config_validation.h"
#include "core/localize/alm_localizer.h"
#include "core/localize/global_localizer.h"
#include "core/localize/monte_carlo_localizer.h"
#include "core/localize/odometry_localizer.h"

namespace psoloc {

Result<std::unique_ptr<Localizer>> make_localizer(std::shared_ptr<const PreparedMap> prepared,
                                                  const LocalizerConfig& config) {
  if (Status s = validate(config); !s.ok()) return make_error("config: " + s.error());
  if (prepared == nullptr) return make_error("map: not prepared");
  if (!same_distance_structure(prepared->distance_config, config.distance)) {
    return make_error("map: prepared with other distance settings than config.distance");
  }

  if (config.optimizer.kind == OptimizerKind::kOdometry) {
    return std::unique_ptr<Localizer>(
        std::make_unique<OdometryLocalizer>(config, prepared->distance));
  }
  if (config.optimizer.kind == OptimizerKind::kMcl) {
    return std::unique_ptr<Localizer>(
        std::make_unique<MonteCarloLocalizer>(config, prepared->distance, prepared->space));
  }
  if (config.global.enabled) {
    auto global = GlobalLocalizer::create(std::move(prepared), config);
    if (!global.ok()) return make_error(global.error());
    return std::unique_ptr<Localizer>(std::move(global).value());
  }
  auto optimizer = make_optimizer(config.optimizer);
  if (!optimizer.ok()) return make_error("config: " + optimizer.error());
  return std::unique_ptr<Localizer>(std::make_unique<AlmLocalizer>(
      config, prepared->distance, prepared->space, std::move(optimizer).value()));
}

Result<std::unique_ptr<Localizer>> make_localizer(const Map& map, const LocalizerConfig& config) {
  // The config first, so a bad config is reported before an expensive field build.
  if (Status s = validate(config); !s.ok()) return make_error("config: " + s.error());
  auto prepared = prepare_map(map, config.distance);
  if (!prepared.ok()) return make_error(prepared.error());
  return make_localizer(std::move(prepared).value(), config);
}

}  // namespace psoloc
