#include "core/localize/make_localizer.h"

#include "core/localize/alm_localizer.h"
#include "core/localize/global_localizer.h"
#include "core/localize/monte_carlo_localizer.h"
#include "core/localize/odometry_localizer.h"
#include "core/map/search_space.h"

namespace psoloc {

Result<std::unique_ptr<Localizer>> make_localizer(const Map& map, const LocalizerConfig& config) {
  if (Status s = validate(config); !s.ok()) return make_error("config: " + s.error());
  if (Status s = validate(map); !s.ok()) return make_error("map: " + s.error());
  auto distance = make_nearest_wall_distance(map, config.distance);
  if (!distance.ok()) return make_error("map: " + distance.error());

  if (config.optimizer.kind == OptimizerKind::kOdometry) {
    return std::unique_ptr<Localizer>(
        std::make_unique<OdometryLocalizer>(config, std::move(distance).value()));
  }
  if (config.optimizer.kind == OptimizerKind::kMcl) {
    if (Status s = validate(config.mcl); !s.ok()) return make_error("config: " + s.error());
    return std::unique_ptr<Localizer>(std::make_unique<MonteCarloLocalizer>(
        config, std::move(distance).value(), make_search_space(map)));
  }
  if (config.global.enabled) {
    auto global = GlobalLocalizer::create(map, config);
    if (!global.ok()) return make_error(global.error());
    return std::unique_ptr<Localizer>(std::move(global).value());
  }
  auto optimizer = make_optimizer(config.optimizer);
  if (!optimizer.ok()) return make_error("config: " + optimizer.error());
  return std::unique_ptr<Localizer>(std::make_unique<AlmLocalizer>(
      config, std::move(distance).value(), make_search_space(map), std::move(optimizer).value()));
}

}  // namespace psoloc
