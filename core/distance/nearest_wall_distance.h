#pragma once

// NearestWallDistance: distance from a map-frame point to the closest wall. The
// fitness of Eq. (3) is the mean of these over the scan's wall points, so this is
// the hot path: implementations take whole batches of points.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>

#include "core/common/result.h"
#include "core/map/map.h"

namespace psoloc {

enum class DistanceMode {
  kEquidistantPoints,  // paper-faithful, Eq. (2): nearest of n equidistant points on the walls
  kExactSegments,      // exact point-to-segment distance
  kDistanceField,      // default: precomputed exact EDT with bilinear lookup
};

struct DistanceConfig {
  DistanceMode mode = DistanceMode::kDistanceField;
  double point_spacing_m = 0.01;     // kEquidistantPoints: spacing of the wall points
  double field_resolution_m = 0.02;  // kDistanceField: grid node spacing
  double field_margin_m = 1.0;       // kDistanceField: how far the field extends past the walls

  bool operator==(const DistanceConfig&) const = default;
};

class NearestWallDistance {
 public:
  virtual ~NearestWallDistance() = default;
  // Distance (m) from one map-frame point to the nearest wall.
  virtual double distance(const Eigen::Vector2d& p) const = 0;
  // out[i] = distance(points[i]); points are (x, y) map-frame pairs.
  virtual void distances(std::span<const Eigen::Vector2f> points, std::span<float> out) const;
};

Result<DistanceMode> parse_distance_mode(const std::string& name);
std::string to_string(DistanceMode mode);

// Builds the chosen mode for a map. Fails with a message on an empty map or a bad
// parameter (spacing or resolution <= 0, or a field that would exceed max_cells).
Result<std::unique_ptr<NearestWallDistance>> make_nearest_wall_distance(
    const Map& map, const DistanceConfig& config);

}  // namespace psoloc
