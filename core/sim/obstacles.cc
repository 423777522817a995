#include "core/sim/obstacles.h"

#include <string>

namespace psoloc {
namespace {

// An axis-aligned box in the robot frame (x ahead, y left), as four world walls.
void add_box(RayWorld& world, const Pose2& robot_pose, double x_min, double x_max, double y_min,
             double y_max) {
  const Eigen::Vector2d c[4] = {
      robot_pose * Eigen::Vector2d(x_min, y_min), robot_pose * Eigen::Vector2d(x_max, y_min),
      robot_pose * Eigen::Vector2d(x_max, y_max), robot_pose * Eigen::Vector2d(x_min, y_max)};
  for (int i = 0; i < 4; ++i) world.segments.push_back({c[i], c[(i + 1) % 4]});
}

}  // namespace

Result<ObstacleKind> obstacle_kind_by_name(std::string_view name) {
  if (name == "none") return ObstacleKind::kNone;
  if (name == "minor") return ObstacleKind::kMinor;
  if (name == "medium") return ObstacleKind::kMedium;
  if (name == "major") return ObstacleKind::kMajor;
  return make_error("unknown obstacle '" + std::string(name) +
                    "' (expected none, minor, medium or major)");
}

const char* obstacle_kind_name(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kNone:
      return "none";
    case ObstacleKind::kMinor:
      return "minor";
    case ObstacleKind::kMedium:
      return "medium";
    case ObstacleKind::kMajor:
      return "major";
  }
  return "none";
}

void add_obstacle(RayWorld& world, ObstacleKind kind, const Pose2& robot_pose, double distance_m) {
  const double d = distance_m;
  switch (kind) {
    case ObstacleKind::kNone:
      return;
    case ObstacleKind::kMinor: {
      constexpr double kRadius = 0.02;
      constexpr double kSide = 0.40;  // leg square, centre to centre
      for (const double dx : {kRadius, kRadius + kSide}) {
        for (const double dy : {-kSide / 2.0, kSide / 2.0}) {
          world.circles.push_back({robot_pose * Eigen::Vector2d(d + dx, dy), kRadius});
        }
      }
      return;
    }
    case ObstacleKind::kMedium: {
      constexpr double kWidth = 0.10;
      constexpr double kLength = 0.25;
      constexpr double kGap = 0.10;
      add_box(world, robot_pose, d, d + kLength, kGap / 2.0, kGap / 2.0 + kWidth);
      add_box(world, robot_pose, d, d + kLength, -kGap / 2.0 - kWidth, -kGap / 2.0);
      return;
    }
    case ObstacleKind::kMajor:
      add_box(world, robot_pose, d, d + 0.50, -0.25, 0.25);
      return;
  }
}

}  // namespace psoloc
