#pragma once

// Polygon helpers for the search space: area and the crossing-number inside test.

#include <Eigen/Core>

#include "core/map/wall_map.h"

namespace psoloc {

// Shoelace area, m^2: positive for counter-clockwise corners, negative for clockwise.
double signed_area(const Polygon& polygon);

// Crossing-number (even-odd) test: true when p is strictly inside. Points exactly on
// an edge may go either way. O(corners).
bool point_in_polygon(const Eigen::Vector2d& p, const Polygon& polygon);

}  // namespace psoloc
