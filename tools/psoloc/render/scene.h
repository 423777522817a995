#pragma once

// Scene: a map figure in one style (plot_style.h): the map (walls black, corners
// orange diamonds, or an occupancy grid with crisp cells), metric axes, a scale
// bar, a legend in the right margin, and what a run put on it: paths, pose
// markers (verified solid, unverified hollow), robot footprints sized from the
// robot, covariance ellipses, scan endpoints, a swarm. Per-item labels ("M3",
// "scan 5") are placed where they overlap no other text, or left out.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/map/map.h"
#include "tools/psoloc/render/legend.h"
#include "tools/psoloc/render/plot_style.h"

namespace psoloc {

// A footprint: a circle of the robot's radius with a heading line.
struct RobotMarker {
  Pose2 pose;
  std::string color = kEstimateColor;
  std::string label{};   // beside the robot, e.g. "M3"; may be empty
  std::string legend{};  // the legend row it belongs to, e.g. "truth"; may be empty
  std::string dash{};    // outline dash ("" solid)
};

// A polyline, broken where consecutive points are more than break_m apart (0 =
// never: a jump is drawn as a line).
struct ScenePath {
  std::vector<Eigen::Vector2d> points{};
  std::string color = kOkabeBlack;
  std::string dash{};
  double width_px = 1.5;
  double break_m = 0.0;
  std::string legend{};
};

// Markers of one kind; markers closer than min_spacing_px to the last drawn one
// are skipped (a 13 000-scan run stays readable).
struct SceneMarkers {
  std::vector<Eigen::Vector2d> points{};
  MarkerShape shape = MarkerShape::kCircle;
  double size_px = 6.0;
  std::string color = kEstimateColor;
  bool filled = true;
  double min_spacing_px = 0.0;
  std::string legend{};
  std::string css_class{};  // when set, the markers are a <g class="..."> (tests find them)
  // When as long as points: a heading tick of size_px from each marker (a
  // hypothesis' theta).
  std::vector<double> headings_rad{};
};

// An ellipse with semi-axes a_m (along angle_rad) and b_m.
struct SceneEllipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double a_m = 0.0;
  double b_m = 0.0;
  double angle_rad = 0.0;
  std::string color = kEstimateColor;
  std::string legend{};
  std::string dash{};
};

// The ellipse of `sigmas` standard deviations of a 2-D position covariance (m^2):
// semi-axes along its eigenvectors.
SceneEllipse position_ellipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance,
                              double sigmas);

struct Scene {
  Map map = WallMap{};
  std::string title{};
  std::vector<ScenePath> paths{};
  std::vector<SceneMarkers> markers{};
  std::vector<SceneEllipse> ellipses{};
  std::vector<RobotMarker> robots{};
  std::vector<Eigen::Vector2d> scan_points{};  // map frame, m
  std::string scan_legend = "scan endpoints";
  std::vector<Pose2> swarm{};  // map frame
  std::string swarm_legend = "final swarm";
  // Lines of text under the legend (e.g. the error of each pose).
  std::vector<std::string> notes{};
  double pixels_per_m = 0.0;     // 0 = about 900 px across the map (whole pixels per grid cell)
  double robot_radius_m = 0.25;  // footprint radius
};

// The grid as a gray PNG file's bytes (occupied black, free white, unknown gray),
// each cell `cell_px` x `cell_px` pixels.
Result<std::vector<uint8_t>> occupancy_grid_png(const OccupancyGrid& grid, int cell_px = 1);

// The SVG document. Fails only when an occupancy grid cannot be encoded as PNG.
Result<std::string> render_scene_svg(const Scene& scene);

}  // namespace psoloc
