#include "tools/psoloc/render/scene.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/io/png_image.h"
#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {

namespace {

// The grid as a gray PNG (occupied black, free white, unknown gray), row 0 at the top.
Result<std::vector<uint8_t>> grid_png(const OccupancyGrid& grid) {
  Image8 image;
  image.width = grid.width;
  image.height = grid.height;
  image.channels = 1;
  image.pixels.resize(static_cast<size_t>(grid.width) * static_cast<size_t>(grid.height));
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const int8_t v = grid.at(col, row);
      uint8_t shade = 205;
      if (v >= 0) shade = grid.is_occupied(col, row) ? 0 : (grid.is_free(col, row) ? 255 : 160);
      image.pixels[static_cast<size_t>(grid.height - 1 - row) * static_cast<size_t>(grid.width) +
                   static_cast<size_t>(col)] = shade;
    }
  }
  // core_io writes PNG files only; go through a private temporary file.
  static std::atomic<int> counter{0};
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("psoloc-render-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".png");
  if (Status s = write_png(path, image); !s.ok()) return make_error(s.error());
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  if (bytes.empty()) return make_error(path.string() + ": could not read back the PNG");
  return bytes;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> map_bounds(const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    if (walls->walls().empty()) return {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
    return walls->bounds();
  }
  return std::get<OccupancyGrid>(map).bounds();
}

void draw_robot(SvgCanvas& canvas, const RobotMarker& robot, double size_m) {
  const Pose2& p = robot.pose;
  // Pepper's footprint drawn as the paper does: a triangle pointing forward.
  const std::vector<Eigen::Vector2d> triangle = {p * Eigen::Vector2d(0.6 * size_m, 0.0),
                                                 p * Eigen::Vector2d(-0.4 * size_m, 0.4 * size_m),
                                                 p * Eigen::Vector2d(-0.4 * size_m, -0.4 * size_m)};
  canvas.polygon(triangle, robot.color, robot.color, 1.0, 0.55);
  canvas.line(p.translation(), p * Eigen::Vector2d(1.6 * size_m, 0.0), "black", 1.5);
  if (!robot.label.empty()) {
    canvas.text(p * Eigen::Vector2d(-0.5 * size_m, 0.6 * size_m), robot.label, 12.0, robot.color);
  }
}

}  // namespace

Result<std::string> render_scene_svg(const Scene& scene) {
  auto [lo, hi] = map_bounds(scene.map);
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  const double pad = 0.05 * extent;
  lo -= Eigen::Vector2d(pad, pad);
  hi += Eigen::Vector2d(pad, pad);
  const double ppm = scene.pixels_per_m > 0.0 ? scene.pixels_per_m : 900.0 / (extent + 2 * pad);
  SvgCanvas canvas(lo, hi, ppm, scene.title.empty() ? 10.0 : 30.0);
  if (!scene.title.empty()) canvas.text_px(10.0, 20.0, scene.title, 14.0, "black");

  if (const auto* walls = std::get_if<WallMap>(&scene.map)) {
    for (const Segment& s : walls->walls()) canvas.line(s.a, s.b, "black", 2.0);
    for (const Eigen::Vector2d& c : walls->corners()) canvas.diamond(c, 5.0, "red");
  } else {
    const OccupancyGrid& grid = std::get<OccupancyGrid>(scene.map);
    Result<std::vector<uint8_t>> png = grid_png(grid);
    if (!png.ok()) return make_error(png.error());
    // Placed at its origin and turned by the origin's yaw; the canvas spans the
    // rotated grid's axis-aligned bounds.
    canvas.png_image(grid.origin, grid.width * grid.resolution_m, grid.height * grid.resolution_m,
                     *png);
  }

  for (const Pose2& particle : scene.swarm) {
    canvas.circle(particle.translation(), 2.0, "#3050d0", 0.6);
  }
  for (const Eigen::Vector2d& point : scene.scan_points) canvas.diamond(point, 3.5, kTruthColor);
  const double robot_size = scene.robot_size_m > 0.0 ? scene.robot_size_m : 0.06 * extent;
  for (const RobotMarker& robot : scene.robots) draw_robot(canvas, robot, robot_size);
  return canvas.str();
}

Result<std::vector<uint8_t>> occupancy_grid_png(const OccupancyGrid& grid) {
  return grid_png(grid);
}

}  // namespace psoloc
