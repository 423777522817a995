#pragma once

// WallMap: the paper's a priori map of corners. Closed polygons (a wall joins each
// pair of consecutive corners, and the last to the first) plus free-standing walls,
// and optionally the free space the robot can be in (a map built from data has it:
// a building's walls seldom close into one polygon).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/common/result.h"
#include "core/map/occupancy_grid.h"
#include "core/map/segment.h"

namespace psoloc {

using Polygon = std::vector<Eigen::Vector2d>;  // corners, m, in order (either winding)

struct WallMap {
  std::vector<Polygon> polygons;
  std::vector<Segment> segments;
  // Where a robot can be: the free cells of this raster (its other cells are not
  // free space). Absent: inside the largest polygon, outside the others
  // (search_space.h). `map build --walls` fills it from the scans' free rays.
  std::optional<OccupancyGrid> free_space;

  // Every wall: the polygon edges (closing edge included) then the free segments.
  std::vector<Segment> walls() const;
  // Every corner of every polygon and both ends of every free segment.
  std::vector<Eigen::Vector2d> corners() const;
  // Axis-aligned bounds of all walls: {min, max}.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
};

// A raster holding only the free space of `grid`: its free cells stay free (0), every
// other cell becomes unknown (-1). The walls are the wall map's, not the grid's.
OccupancyGrid free_space_of(const OccupancyGrid& grid);

// Checks a wall map for use: at least one wall, finite coordinates, polygons with at
// least 3 corners, no zero-length wall, a free_space raster that is a valid grid with
// at least one free cell. The message names the offending field, e.g.
// "polygons[0][2].x is NaN".
Status validate(const WallMap& map);

}  // namespace psoloc
