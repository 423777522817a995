#include "tools/psoloc/render/scene.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#include <Eigen/Eigenvalues>

#include "core/io/png_image.h"
#include "tools/psoloc/render/axes.h"
#include "tools/psoloc/render/svg_canvas.h"

namespace psoloc {

namespace {

// The grid as a gray PNG (occupied black, free white, unknown gray), row 0 at the top.
// Each cell is cell_px x cell_px pixels, so a viewer that scales smoothly still
// shows square cells.
Result<std::vector<uint8_t>> grid_png(const OccupancyGrid& grid, int cell_px) {
  const int k = std::max(1, cell_px);
  Image8 image;
  image.width = grid.width * k;
  image.height = grid.height * k;
  image.channels = 1;
  image.pixels.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      const int8_t v = grid.at(col, row);
      uint8_t shade = 205;
      if (v >= 0) shade = grid.is_occupied(col, row) ? 0 : (grid.is_free(col, row) ? 255 : 160);
      for (int dy = 0; dy < k; ++dy) {
        const size_t out_row = static_cast<size_t>(grid.height - 1 - row) * static_cast<size_t>(k) +
                               static_cast<size_t>(dy);
        for (int dx = 0; dx < k; ++dx) {
          image.pixels[out_row * static_cast<size_t>(image.width) +
                       static_cast<size_t>(col * k + dx)] = shade;
        }
      }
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

// The smallest part of a free-space raster that holds all its free cells (its
// unknown margin would stretch the figure far past the walls).
OccupancyGrid crop_to_free_cells(const OccupancyGrid& grid) {
  int col0 = grid.width, row0 = grid.height, col1 = -1, row1 = -1;
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      if (!grid.is_free(col, row)) continue;
      col0 = std::min(col0, col);
      col1 = std::max(col1, col);
      row0 = std::min(row0, row);
      row1 = std::max(row1, row);
    }
  }
  if (col1 < 0) return grid;
  OccupancyGrid out = grid;
  out.width = col1 - col0 + 1;
  out.height = row1 - row0 + 1;
  const Eigen::Vector2d corner =
      grid.origin * Eigen::Vector2d(col0 * grid.resolution_m, row0 * grid.resolution_m);
  out.origin = Pose2(corner.x(), corner.y(), grid.origin.theta);
  out.cells.clear();
  for (int row = row0; row <= row1; ++row) {
    for (int col = col0; col <= col1; ++col) out.cells.push_back(grid.at(col, row));
  }
  return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> map_bounds(const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    if (walls->walls().empty()) return {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
    auto bounds = walls->bounds();
    if (walls->free_space) {
      const auto [lo, hi] = crop_to_free_cells(*walls->free_space).bounds();
      bounds = {bounds.first.cwiseMin(lo), bounds.second.cwiseMax(hi)};
    }
    return bounds;
  }
  return std::get<OccupancyGrid>(map).bounds();
}

void draw_robot(SvgCanvas& canvas, const RobotMarker& robot, double radius_m) {
  const Pose2& p = robot.pose;
  std::vector<Eigen::Vector2d> outline;
  constexpr int kSides = 32;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * kPi * i / kSides;
    outline.push_back(p * Eigen::Vector2d(radius_m * std::cos(a), radius_m * std::sin(a)));
  }
  canvas.polygon(outline, robot.color, robot.color, 1.2, 0.12, robot.dash);
  canvas.line(p.translation(), p * Eigen::Vector2d(1.4 * radius_m, 0.0), robot.color, 1.5);
  canvas.circle(p.translation(), 1.5, robot.color);
}

void draw_path(SvgCanvas& canvas, const ScenePath& path) {
  std::vector<Eigen::Vector2d> piece;
  for (const Eigen::Vector2d& p : path.points) {
    if (!piece.empty() && path.break_m > 0.0 && (p - piece.back()).norm() > path.break_m) {
      canvas.polyline(piece, path.color, path.width_px, 1.0, path.dash);
      piece.clear();
    }
    piece.push_back(p);
  }
  canvas.polyline(piece, path.color, path.width_px, 1.0, path.dash);
}

void draw_markers(SvgCanvas& canvas, const SceneMarkers& markers) {
  const bool with_headings = markers.headings_rad.size() == markers.points.size();
  if (!markers.css_class.empty()) canvas.group_begin(markers.css_class);
  std::optional<Eigen::Vector2d> last;
  for (size_t i = 0; i < markers.points.size(); ++i) {
    const Eigen::Vector2d& p = markers.points[i];
    const Eigen::Vector2d at = canvas.to_px(p);
    if (last && (at - *last).norm() < markers.min_spacing_px) continue;
    canvas.marker(p, markers.shape, markers.size_px, markers.color, markers.filled);
    if (with_headings) {
      const double heading = markers.headings_rad[i];
      const Eigen::Vector2d tip = p + markers.size_px / canvas.pixels_per_m() *
                                          Eigen::Vector2d(std::cos(heading), std::sin(heading));
      canvas.line(p, tip, markers.color, std::max(1.0, markers.size_px / 5.0));
    }
    last = at;
  }
  if (!markers.css_class.empty()) canvas.group_end();
}

}  // namespace

Result<std::string> render_scene_svg(const Scene& scene) {
  auto [lo, hi] = map_bounds(scene.map);
  const OccupancyGrid* grid = std::get_if<OccupancyGrid>(&scene.map);
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  // Whole cells of padding and whole pixels per cell keep grid cells on pixel edges.
  const double cell_m = grid ? grid->resolution_m : 0.0;
  double pad = 0.04 * extent;
  if (cell_m > 0.0) pad = std::ceil(pad / cell_m) * cell_m;
  lo -= Eigen::Vector2d(pad, pad);
  hi += Eigen::Vector2d(pad, pad);
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  double ppm = scene.pixels_per_m > 0.0 ? scene.pixels_per_m : 900.0 / span;
  int cell_px = 1;
  if (cell_m > 0.0 && scene.pixels_per_m <= 0.0 && ppm * cell_m >= 1.0) {
    cell_px = static_cast<int>(std::floor(ppm * cell_m));
    ppm = cell_px / cell_m;
  } else if (cell_m > 0.0 && ppm * cell_m >= 2.0) {
    cell_px = static_cast<int>(std::lround(ppm * cell_m));
  }
  cell_px = std::min(cell_px, 8);  // the PNG copy; the SVG scales the rest, nearest-neighbour

  // The legend rows, in drawing order, from what the scene holds.
  std::vector<LegendEntry> legend;
  if (std::holds_alternative<WallMap>(scene.map)) {
    legend.push_back({"map walls", LegendSymbol::kLine, kOkabeBlack, "", MarkerShape::kCircle});
    legend.push_back(
        {"map corners", LegendSymbol::kMarker, kCornerColor, "", MarkerShape::kDiamond, true});
  }
  for (const ScenePath& p : scene.paths) {
    if (!p.legend.empty()) legend.push_back({p.legend, LegendSymbol::kLine, p.color, p.dash});
  }
  for (const SceneMarkers& m : scene.markers) {
    if (!m.legend.empty() && !m.points.empty()) {
      legend.push_back({m.legend, LegendSymbol::kMarker, m.color, "", m.shape, m.filled});
    }
  }
  for (const RobotMarker& r : scene.robots) {
    if (!r.legend.empty()) legend.push_back({r.legend, LegendSymbol::kFootprint, r.color, r.dash});
  }
  for (const SceneEllipse& e : scene.ellipses) {
    if (!e.legend.empty()) legend.push_back({e.legend, LegendSymbol::kEllipse, e.color, e.dash});
  }
  if (!scene.scan_points.empty()) {
    legend.push_back(
        {scene.scan_legend, LegendSymbol::kMarker, kScanColor, "", MarkerShape::kDiamond, true});
  }
  if (!scene.swarm.empty()) {
    legend.push_back(
        {scene.swarm_legend, LegendSymbol::kMarker, kSwarmColor, "", MarkerShape::kCircle, true});
  }
  legend = unique_entries(legend);
  double side_w = legend_width_px(legend);
  for (const std::string& note : scene.notes) {
    side_w = std::max(side_w, text_width_px(note, kLegendFontPx));
  }
  side_w = std::max(side_w, 120.0);
  const double side_h = legend_height_px(legend) + 40.0 + 18.0 * scene.notes.size();
  Margins margins{kAxesLeftPx, scene.title.empty() ? 14.0 : 36.0, side_w + 34.0, kAxesBottomPx};
  const double plot_h = (hi.y() - lo.y()) * ppm;
  if (side_h > plot_h) margins.bottom_px += side_h - plot_h;
  SvgCanvas canvas(lo, hi, ppm, margins);
  if (!scene.title.empty()) {
    // Shrunk to fit the figure's width.
    const double size =
        std::min(14.0, 14.0 * (canvas.width_px() - 20.0) / text_width_px(scene.title, 14.0));
    canvas.text_px(10.0, 22.0, scene.title, size, kOkabeBlack);
  }
  draw_metric_axes(canvas);

  if (const auto* walls = std::get_if<WallMap>(&scene.map)) {
    if (walls->free_space) {
      // The free space under the walls: free white, the rest grey.
      const OccupancyGrid free = crop_to_free_cells(*walls->free_space);
      Result<std::vector<uint8_t>> png = grid_png(free, cell_px);
      if (!png.ok()) return make_error(png.error());
      canvas.png_image(free.origin, free.width * free.resolution_m, free.height * free.resolution_m,
                       *png);
    }
    for (const Segment& s : walls->walls()) canvas.line(s.a, s.b, kOkabeBlack, 2.0);
    for (const Eigen::Vector2d& c : walls->corners()) canvas.diamond(c, 4.0, kCornerColor);
  } else {
    Result<std::vector<uint8_t>> png = grid_png(*grid, cell_px);
    if (!png.ok()) return make_error(png.error());
    // Placed at its origin and turned by the origin's yaw; the canvas spans the
    // rotated grid's axis-aligned bounds.
    canvas.png_image(grid->origin, grid->width * grid->resolution_m,
                     grid->height * grid->resolution_m, *png);
  }

  for (const Pose2& particle : scene.swarm) {
    canvas.circle(particle.translation(), 2.0, kSwarmColor, 0.7);
  }
  for (const ScenePath& p : scene.paths) draw_path(canvas, p);
  for (const SceneEllipse& e : scene.ellipses) {
    canvas.ellipse(e.center, e.a_m, e.b_m, e.angle_rad, e.color, 1.2, e.dash);
  }
  for (const RobotMarker& robot : scene.robots) draw_robot(canvas, robot, scene.robot_radius_m);
  for (const SceneMarkers& m : scene.markers) draw_markers(canvas, m);
  for (const Eigen::Vector2d& point : scene.scan_points) {
    canvas.marker(point, MarkerShape::kDiamond, 5.0, kScanColor, true);
  }
  // Labels last, each where it overlaps no text drawn before it.
  for (const RobotMarker& robot : scene.robots) {
    if (!robot.label.empty())
      canvas.label(robot.pose.translation(), robot.label, 11.0, robot.color);
  }

  const double side_x = canvas.plot_right_px() + 16.0;
  double side_y = canvas.plot_top_px();
  draw_legend(canvas, side_x, side_y, legend);
  side_y += legend_height_px(legend) + 6.0;
  side_y += draw_scale_bar(canvas, side_x, side_y, side_w);
  for (const std::string& note : scene.notes) {
    side_y += 16.0;
    canvas.text_px(side_x, side_y, note, kLegendFontPx, kOkabeBlack);
  }
  return canvas.str();
}

SceneEllipse position_ellipse(const Eigen::Vector2d& center, const Eigen::Matrix2d& covariance,
                              double sigmas) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const Eigen::Vector2d values = solver.eigenvalues().cwiseMax(0.0);  // ascending
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  SceneEllipse e;
  e.center = center;
  e.a_m = sigmas * std::sqrt(values(1));
  e.b_m = sigmas * std::sqrt(values(0));
  e.angle_rad = std::atan2(major.y(), major.x());
  return e;
}

Result<std::vector<uint8_t>> occupancy_grid_png(const OccupancyGrid& grid, int cell_px) {
  return grid_png(grid, cell_px);
}

}  // namespace psoloc
