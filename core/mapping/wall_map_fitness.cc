#include "core/mapping/wall_map_fitness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/distance/nearest_wall_distance.h"
#include "core/eval/localization_metrics.h"
#include "core/map/search_space.h"

namespace psoloc {
namespace {

// Exact point-to-wall distances (for a grid: to the occupied cells' centres) of
// every point; NaN where the map has no wall to measure against.
std::vector<float> exact_distances(const Map& map, const std::vector<Eigen::Vector2f>& points) {
  DistanceConfig config;
  config.mode = DistanceMode::kExactSegments;
  std::vector<float> out(points.size(), std::nanf(""));
  auto distance = make_nearest_wall_distance(map, config);
  if (distance.ok()) (*distance)->distances(points, out);
  return out;
}

// The returns of each scan, in accumulate_scan_points' order.
std::vector<size_t> returns_per_scan(const std::vector<PosedScan>& scans) {
  std::vector<size_t> counts;
  for (const PosedScan& posed : scans) {
    size_t n = 0;
    for (const Laser& laser : posed.scan.lasers) {
      for (size_t i = 0; i < laser.ranges_m.size(); ++i) n += laser.is_return(i);
    }
    counts.push_back(n);
  }
  return counts;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Robust 1-sigma of the Gaussian core of the residuals: 1.4826 x the median of the
// residuals inside a band, the band then set to 3 sigma, until it settles. Starting
// from the extraction's inlier band, but converging to the data's own spread from
// a band too narrow (the median of a narrow band grows it) or too wide (outliers
// inflate sigma, the next band drops them). Each round O(points).
double residual_sigma(const std::vector<float>& distances, double start_band_m) {
  constexpr double kMadToSigma = 1.4826;
  constexpr int kMaxRounds = 50;
  double band = start_band_m;
  double sigma = 0.0;
  for (int round = 0; round < kMaxRounds; ++round) {
    std::vector<double> inside;
    for (float d : distances) {
      if (d < band) inside.push_back(d);
    }
    if (inside.empty()) break;
    const double next = kMadToSigma * median(std::move(inside));
    const bool settled = std::abs(next - sigma) <= 1e-3 * next;
    sigma = next;
    band = 3.0 * sigma;
    if (settled || !(band > 0.0)) break;
  }
  return sigma;
}

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * share);
  return text;
}

}  // namespace

WallMapFitness measure_wall_map_fitness(const WallMap& map, const OccupancyGrid& grid,
                                        const std::vector<PosedScan>& scans,
                                        const LineExtractionConfig& lines) {
  WallMapFitness fitness;
  std::vector<Eigen::Vector2f> points;
  for (const Eigen::Vector2d& p : accumulate_scan_points(scans)) points.push_back(p.cast<float>());
  fitness.endpoints = points.size();
  const std::vector<float> to_wall = exact_distances(Map(map), points);
  const std::vector<float> to_cell = exact_distances(Map(grid), points);

  fitness.noise_m = residual_sigma(to_wall, lines.inlier_distance_m);
  fitness.tolerance_m = std::max(3.0 * fitness.noise_m, lines.voxel_m);
  const double cell_tolerance_m = fitness.tolerance_m + 0.5 * grid.resolution_m;
  size_t on_wall = 0, on_cell = 0;
  size_t begin = 0;
  size_t run = 0;  // consecutive lost scans
  const std::vector<size_t> returns = returns_per_scan(scans);
  for (size_t scan_index = 0; scan_index < returns.size(); ++scan_index) {
    const size_t count = returns[scan_index];
    size_t scan_wall = 0, scan_cell = 0;
    for (size_t i = begin; i < begin + count; ++i) {
      scan_wall += to_wall[i] <= fitness.tolerance_m;
      scan_cell += to_cell[i] <= cell_tolerance_m;
    }
    begin += count;
    on_wall += scan_wall;
    on_cell += scan_cell;
    if (count == 0) continue;
    ++fitness.scans;
    const bool wall_pins = 2 * scan_wall > count;
    const bool grid_pins = 2 * scan_cell > count;
    fitness.wall_pinned += wall_pins;
    fitness.grid_pinned += grid_pins;
    if (grid_pins && !wall_pins) {
      if (fitness.lost_scans == 0) fitness.first_lost_scan = scan_index;
      ++fitness.lost_scans;
      ++run;
      fitness.longest_lost_run = std::max(fitness.longest_lost_run, run);
    } else {
      run = 0;
    }
  }
  const double n = static_cast<double>(std::max<size_t>(points.size(), 1));
  fitness.wall_explained = static_cast<double>(on_wall) / n;
  fitness.grid_explained = static_cast<double>(on_cell) / n;

  // Chance explanations at wrong poses, on at most kChanceScans evenly spaced scans.
  constexpr size_t kChanceScans = 300;
  // Just outside what the real-log judge still calls right.
  constexpr double kWrongShiftM = kReferenceTolerance.translation_m;
  constexpr double kWrongTurnRad = kReferenceTolerance.rotation_rad;
  const std::vector<Pose2> wrongs = {Pose2(kWrongShiftM, 0, 0),  Pose2(-kWrongShiftM, 0, 0),
                                     Pose2(0, kWrongShiftM, 0),  Pose2(0, -kWrongShiftM, 0),
                                     Pose2(0, 0, kWrongTurnRad), Pose2(0, 0, -kWrongTurnRad)};
  std::vector<PosedScan> shifted;
  const size_t stride = std::max<size_t>(1, scans.size() / kChanceScans);
  for (size_t i = 0; i < scans.size(); i += stride) {
    for (const Pose2& wrong : wrongs) shifted.push_back({scans[i].pose * wrong, scans[i].scan});
  }
  std::vector<Eigen::Vector2f> shifted_points;
  for (const Eigen::Vector2d& p : accumulate_scan_points(shifted)) {
    shifted_points.push_back(p.cast<float>());
  }
  if (!shifted_points.empty()) {
    const std::vector<float> wall_d = exact_distances(Map(map), shifted_points);
    const std::vector<float> cell_d = exact_distances(Map(grid), shifted_points);
    size_t wall_hits = 0, cell_hits = 0;
    for (size_t i = 0; i < shifted_points.size(); ++i) {
      wall_hits += wall_d[i] <= fitness.tolerance_m;
      cell_hits += cell_d[i] <= cell_tolerance_m;
    }
    fitness.wall_chance =
        static_cast<double>(wall_hits) / static_cast<double>(shifted_points.size());
    fitness.grid_chance =
        static_cast<double>(cell_hits) / static_cast<double>(shifted_points.size());
  }

  const auto wall_space = make_search_space(Map(map));
  const auto grid_space = make_search_space(Map(grid));
  for (const PosedScan& s : scans) {
    if (!grid_space->contains(s.pose.translation())) continue;
    ++fitness.poses;
    fitness.poses_in_free_space += wall_space->contains(s.pose.translation());
  }

  if (points.empty()) {
    fitness.reason = "the scans have no returns to check the walls against";
  } else if (fitness.lost_scans > 0) {
    fitness.reason = std::to_string(fitness.lost_scans) + " of " + std::to_string(fitness.scans) +
                     " scans that the grid explains are not explained by the walls (first: scan " +
                     std::to_string(fitness.first_lost_scan) + ", longest run " +
                     std::to_string(fitness.longest_lost_run) +
                     "); walls are missing there (try a smaller --min-length or --min-inliers)";
  } else if (fitness.wall_explained * fitness.grid_chance <
             fitness.grid_explained * fitness.wall_chance) {
    fitness.reason = "the walls tell a right pose from a wrong one less well than the grid (" +
                     percent(fitness.wall_explained) + " explained at the right poses, " +
                     percent(fitness.wall_chance) + " at wrong ones; grid " +
                     percent(fitness.grid_explained) + " and " + percent(fitness.grid_chance) +
                     "): many short segments explain clutter anywhere (try a larger "
                     "--min-length or --min-inliers)";
  } else if (fitness.poses_in_free_space < fitness.poses) {
    fitness.reason = std::to_string(fitness.poses - fitness.poses_in_free_space) + " of " +
                     std::to_string(fitness.poses) +
                     " scan poses lie outside the wall map's free space";
  }
  fitness.fit = fitness.reason.empty();
  return fitness;
}

std::string describe(const WallMapFitness& f) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%s: %s of %zu endpoints within %.1f cm of a wall (max(3 sigma, voxel), "
                "sigma %.1f cm), grid %s; walls explain the majority of %zu of %zu scans, grid "
                "%zu; %zu of %zu poses in free space; at wrong poses %s, grid %s",
                f.fit ? "fit for localization" : "UNFIT for localization",
                percent(f.wall_explained).c_str(), f.endpoints, 100.0 * f.tolerance_m,
                100.0 * f.noise_m, percent(f.grid_explained).c_str(), f.wall_pinned, f.scans,
                f.grid_pinned, f.poses_in_free_space, f.poses, percent(f.wall_chance).c_str(),
                percent(f.grid_chance).c_str());
  std::string out = text;
  if (!f.fit) out += ": " + f.reason;
  return out;
}

}  // namespace psoloc
