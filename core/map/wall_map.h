#pragma once

// WallMap: the paper's a priori map of corners. Closed polygons (a wall joins each
// pair of consecutive corners, and the last to the first) plus free-standing walls.

#include <Eigen/Core>
#include <vector>

#include "core/common/result.h"
#include "core/map/segment.h"

namespace psoloc {

using Polygon = std::vector<Eigen::Vector2d>;  // corners, m, in order (either winding)

struct WallMap {
  std::vector<Polygon> polygons;
  std::vector<Segment> segments;

  // Every wall: the polygon edges (closing edge included) then the free segments.
  std::vector<Segment> walls() const;
  // Every corner of every polygon and both ends of every free segment.
  std::vector<Eigen::Vector2d> corners() const;
  // Axis-aligned bounds of all walls: {min, max}.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
};

// Checks a wall map for use: at least one wall, finite coordinates, polygons with at
// least 3 corners, no zero-length wall. The message names the offending field,
// e.g. "polygons[0][2].x is NaN".
Status validate(const WallMap& map);

}  // namespace psoloc
