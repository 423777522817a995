#include "core/distance/nearest_wall_distance.h"

#include "core/distance/distance_field.h"
#include "core/distance/equidistant_wall_points.h"
#include "core/distance/exact_segment_distance.h"

namespace psoloc {

void NearestWallDistance::distances(std::span<const Eigen::Vector2f> points,
                                    std::span<float> out) const {
  const size_t n = points.size() < out.size() ? points.size() : out.size();
  for (size_t i = 0; i < n; ++i) {
    out[i] = static_cast<float>(distance(points[i].cast<double>()));
  }
}

Result<DistanceMode> parse_distance_mode(const std::string& name) {
  if (name == "equidistant_points") return DistanceMode::kEquidistantPoints;
  if (name == "exact_segments") return DistanceMode::kExactSegments;
  if (name == "distance_field") return DistanceMode::kDistanceField;
  return make_error("distance mode: unknown '" + name +
                    "' (expected equidistant_points, exact_segments or distance_field)");
}

std::string to_string(DistanceMode mode) {
  switch (mode) {
    case DistanceMode::kEquidistantPoints:
      return "equidistant_points";
    case DistanceMode::kExactSegments:
      return "exact_segments";
    case DistanceMode::kDistanceField:
      return "distance_field";
  }
  return "unknown";
}

Result<std::unique_ptr<NearestWallDistance>> make_nearest_wall_distance(
    const Map& map, const DistanceConfig& config) {
  switch (config.mode) {
    case DistanceMode::kEquidistantPoints: {
      auto built = EquidistantWallPoints::build(map, config.point_spacing_m);
      if (!built.ok()) return make_error(built.error());
      return std::unique_ptr<NearestWallDistance>(std::move(built).value());
    }
    case DistanceMode::kExactSegments: {
      auto built = ExactSegmentDistance::build(map);
      if (!built.ok()) return make_error(built.error());
      return std::unique_ptr<NearestWallDistance>(std::move(built).value());
    }
    case DistanceMode::kDistanceField: {
      auto built = DistanceField::build(map, config);
      if (!built.ok()) return make_error(built.error());
      return std::unique_ptr<NearestWallDistance>(
          std::make_unique<DistanceField>(std::move(built).value()));
    }
  }
  return make_error("mode: unknown distance mode");
}

}  // namespace psoloc
