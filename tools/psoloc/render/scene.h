#pragma once

// Scene: what a figure in the style of the paper shows. Walls are black lines and
// corners red diamonds (an occupancy grid is drawn as an embedded image instead);
// the robot is a triangle with a heading line (ground truth green, estimate red);
// the scan's wall points are green diamonds; the swarm's particles small dots.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/map/map.h"

namespace psoloc {

inline constexpr const char* kTruthColor = "#1a9e1a";
inline constexpr const char* kEstimateColor = "#d62020";

struct RobotMarker {
  Pose2 pose;
  std::string color = kEstimateColor;
  std::string label;  // drawn beside the robot, e.g. "M3"; may be empty
};

struct Scene {
  Map map = WallMap{};
  std::vector<RobotMarker> robots;
  std::vector<Eigen::Vector2d> scan_points;  // map frame, m
  std::vector<Pose2> swarm;                  // map frame
  std::string title;
  double pixels_per_m = 0.0;  // 0 = about 900 px across the map
  double robot_size_m = 0.0;  // triangle length; 0 = from the map's extent
};

// The grid as a gray PNG file's bytes (occupied black, free white, unknown gray),
// for figures that draw over a map (bench real).
Result<std::vector<uint8_t>> occupancy_grid_png(const OccupancyGrid& grid);

// The SVG document. Fails only when an occupancy grid cannot be encoded as PNG.
Result<std::string> render_scene_svg(const Scene& scene);

}  // namespace psoloc
