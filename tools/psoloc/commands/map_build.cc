// `psoloc map build`: an occupancy grid (or, with --walls, a wall map) from a log
// whose poses are taken as known, e.g. a GMapping-corrected log, whose FLASER
// lines carry the corrected pose. The map is in the log's pose frame.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/io/carmen_log.h"
#include "core/io/log_posed_scans.h"
#include "core/io/map_server_map.h"
#include "core/io/wall_map_yaml.h"
#include "core/mapping/line_extraction.h"
#include "core/mapping/occupancy_mapping.h"
#include "core/mapping/wall_map_from_scans.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {
namespace {

struct MapBuildOptions {
  std::string log_path;
  std::string out_path;
  bool walls = false;
  size_t max_scans = 0;
  OccupancyMappingConfig grid;
  LineExtractionConfig lines;
  double merge_angle_deg = rad_to_deg(LineExtractionConfig{}.merge_angle_rad);
};

void run_map_build(const MapBuildOptions& options) {
  CarmenReadOptions read_options;
  read_options.max_scans = options.max_scans;
  Result<CarmenLog> log = read_carmen_log(options.log_path, read_options);
  if (!log.ok()) throw CommandError(log.error());
  const std::vector<PosedScan> scans = posed_scans(*log);
  if (options.walls) {
    LineExtractionConfig lines = options.lines;
    lines.merge_angle_rad = deg_to_rad(options.merge_angle_deg);
    Result<WallMapBuild> build = build_wall_map_from_scans(scans, lines, options.grid);
    if (!build.ok()) throw CommandError(build.error());
    const WallMap& map = build->map;
    if (Status s = save_wall_map_yaml(options.out_path, map); !s.ok()) {
      throw CommandError(s.error());
    }
    size_t free_cells = 0;
    for (int8_t c : map.free_space->cells) free_cells += c == OccupancyGrid::kFree;
    std::printf(
        "wrote %s: %zu polygons, %zu free segments, %zu walls, %zu free cells of %.3f m, "
        "from %zu scans\n",
        options.out_path.c_str(), map.polygons.size(), map.segments.size(), map.walls().size(),
        free_cells, map.free_space->resolution_m, scans.size());
    // Refusing (non-zero exit) rather than warning: a script that builds a map and
    // localizes with it must stop here, not report poses against walls that are not
    // there. The map stays written, for `psoloc render` to show what went wrong.
    if (!build->fitness.fit) {
      throw CommandError(options.out_path + " (kept for inspection): " + describe(build->fitness));
    }
    std::printf("%s\n", describe(build->fitness).c_str());
    return;
  }
  Result<OccupancyGrid> grid = build_occupancy_grid(scans, options.grid);
  if (!grid.ok()) throw CommandError(grid.error());
  if (Status s = save_map_server_map(options.out_path, *grid); !s.ok()) {
    throw CommandError(s.error());
  }
  size_t occupied = 0, free = 0;
  for (int8_t c : grid->cells) {
    occupied += c == OccupancyGrid::kOccupied;
    free += c == OccupancyGrid::kFree;
  }
  std::printf(
      "wrote %s: %d x %d cells at %.3f m, origin (%.3f, %.3f); %zu occupied, %zu free, "
      "from %zu scans\n",
      options.out_path.c_str(), grid->width, grid->height, grid->resolution_m, grid->origin.x,
      grid->origin.y, occupied, free, scans.size());
}

}  // namespace

void add_map_build_command(CLI::App& app) {
  // `map` is a group that the network build also fills (map put/get/ls/rm); join
  // it when it exists, so this works with and without the network commands.
  const std::vector<CLI::App*> existing =
      app.get_subcommands([](CLI::App* sub) { return sub->get_name() == "map"; });
  CLI::App* map = existing.empty() ? nullptr : existing.front();
  if (map == nullptr) {
    map = app.add_subcommand("map", "Build maps (and, with the network build, manage a server's)");
    map->require_subcommand(1);
  }
  auto options = std::make_shared<MapBuildOptions>();
  CLI::App* build = map->add_subcommand(
      "build", "Build a map from a log with known poses (e.g. a GMapping-corrected log)");
  build->add_option("--log", options->log_path, "CARMEN log whose poses are known (.gz, .xz ok)")
      ->required()
      ->check(CLI::ExistingFile);
  build->add_option("--out", options->out_path, "Map YAML to write (grid: + .pgm beside it)")
      ->required();
  build->add_flag("--walls", options->walls,
                  "Extract a wall map (RANSAC lines, merged, corners) instead of a grid");
  build->add_option("--max-scans", options->max_scans, "Only the first N scans")
      ->check(whole_number_of<size_t>());
  build->add_option("--resolution", options->grid.resolution_m, "Grid cell size, m")
      ->capture_default_str();
  build
      ->add_option("--max-range", options->grid.max_range_m,
                   "Readings at or beyond this are no-returns, m (0 = the laser's range_max)")
      ->capture_default_str();
  build
      ->add_option("--no-return-free", options->grid.no_return_free_m,
                   "A no-return clears free space this far, m (0 = not at all)")
      ->capture_default_str();
  build->add_option("--hit", options->grid.log_odds_hit, "Log-odds added at an endpoint")
      ->capture_default_str();
  build->add_option("--miss", options->grid.log_odds_miss, "Log-odds added along a beam (< 0)")
      ->capture_default_str();
  build->add_option("--seed", options->lines.seed, "RANSAC seed (--walls)")
      ->check(whole_number_of<uint64_t>())
      ->capture_default_str();
  build
      ->add_option("--inlier-distance", options->lines.inlier_distance_m,
                   "RANSAC inlier distance, m (--walls)")
      ->capture_default_str();
  build
      ->add_option("--min-inliers", options->lines.min_inliers,
                   "Fewest points that make a line (--walls)")
      ->capture_default_str();
  build
      ->add_option("--min-length", options->lines.min_segment_length_m,
                   "Shortest wall kept, m (--walls)")
      ->capture_default_str();
  build
      ->add_option("--max-gap", options->lines.max_gap_m,
                   "Split a line at point gaps wider than this, m (--walls)")
      ->capture_default_str();
  build
      ->add_option("--corner-distance", options->lines.corner_distance_m,
                   "Farthest a wall end moves to meet a corner, m (--walls)")
      ->capture_default_str();
  build
      ->add_option("--merge-angle-deg", options->merge_angle_deg,
                   "Collinear merge angle, deg (--walls)")
      ->capture_default_str();
  build->callback([options] { run_map_build(*options); });
}

}  // namespace psoloc
