// `psoloc simulate`: the paper's simulator (section 3.2) as a command. Drives the
// robot along M1..M7 (or --poses) through the corner-perturbed bundled workspace,
// or along the path of one of the worlds with repeated structure (--world: its
// hand-drawn path, or with --random-path SEED a random one through it), and
// writes a CARMEN log (ODOM, ROBOTLASER1 per laser, TRUEPOS) and, on request, the
// *unperturbed* map the localizer should get and the ground truth as TUM.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_writer.h"
#include "core/io/wall_map_yaml.h"
#include "core/sim/random_path.h"
#include "core/sim/simulation.h"
#include "core/sim/worlds/worlds.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"
#include "tools/psoloc/run/number_option.h"

namespace psoloc {

namespace {

struct SimulateOptions {
  std::string out_path;
  std::string map_out_path;
  std::string truth_out_path;
  std::string world;
  std::optional<uint64_t> random_path;  // the seed of a random path through the world
  uint64_t seed = 1;
  double pcl_percent = 0.0;
  double pcc_percent = 0.0;
  std::string lasers = "pepper";
  std::string poses_path;
  int steps_between = 0;
  std::string obstacle = "none";
  double obstacle_distance_m = 1.5;
  bool odom_slip = false;
  bool odom_drift = false;
};

// "x y theta_deg" per line; '#' starts a comment. Errors name file and line.
std::vector<Pose2> read_poses(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CommandError(path + ": cannot open");
  std::vector<Pose2> poses;
  std::string line;
  size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double x = 0.0;
    double y = 0.0;
    double theta_deg = 0.0;
    std::string extra;
    if (!(fields >> x >> y >> theta_deg) || (fields >> extra) || !std::isfinite(x) ||
        !std::isfinite(y) || !std::isfinite(theta_deg)) {
      throw CommandError(path + ":" + std::to_string(number) +
                         ": expected 'x y theta_deg' (three finite numbers)");
    }
    poses.emplace_back(x, y, normalize_angle(deg_to_rad(theta_deg)));
  }
  if (poses.empty()) throw CommandError(path + ": no poses");
  return poses;
}

std::string describe(const SimulateOptions& o) {
  const std::string random_path =
      o.random_path ? " --random-path " + std::to_string(*o.random_path) : "";
  char buffer[512];
  std::snprintf(
      buffer, sizeof buffer,
      "psoloc simulate%s%s%s --seed %llu --pcl %g --pcc %g --lasers %s --steps-between %d "
      "--obstacle %s --obstacle-distance %g%s%s",
      o.world.empty() ? "" : " --world ", o.world.c_str(), random_path.c_str(),
      static_cast<unsigned long long>(o.seed), o.pcl_percent, o.pcc_percent, o.lasers.c_str(),
      o.steps_between, o.obstacle.c_str(), o.obstacle_distance_m, o.odom_slip ? " --odom-slip" : "",
      o.odom_drift ? " --odom-drift" : "");
  return buffer;
}

void run_simulate(const SimulateOptions& options) {
  SimulationConfig config;
  Result<LidarLayout> layout = lidar_layout_by_name(options.lasers);
  if (!layout.ok()) throw CommandError("--lasers: " + layout.error());
  config.layout = std::move(layout).value();
  Result<ObstacleKind> obstacle = obstacle_kind_by_name(options.obstacle);
  if (!obstacle.ok()) throw CommandError("--obstacle: " + obstacle.error());
  config.obstacle = *obstacle;
  config.obstacle_distance_m = options.obstacle_distance_m;
  config.pcl_percent = options.pcl_percent;
  config.pcc_percent = options.pcc_percent;
  config.steps_between = options.steps_between;
  config.seed = options.seed;
  config.odometry.slip = options.odom_slip;
  config.odometry.drift = options.odom_drift;
  if (!options.poses_path.empty()) config.path = read_poses(options.poses_path);
  std::string where =
      "simulated in psoloc's bundled 4 x 3.2 m workspace (a reconstruction of the paper's lab)";
  std::string unique_note;
  if (!options.world.empty()) {
    Result<World> world = world_by_name(options.world);
    if (!world.ok()) throw CommandError("--world: " + world.error());
    if (options.random_path) {
      Result<World> random = with_random_path(*world, *options.random_path);
      if (!random.ok()) throw CommandError("--random-path: " + random.error());
      world = std::move(random).value();
    }
    config.workspace = world->map;
    config.path = world_path_steps(*world);
    where = "simulated in world " + world->name + ": " + world->summary;
    if (options.random_path) {
      where += "; random path " + std::to_string(*options.random_path) + " (" +
               std::to_string(world->waypoints.size()) + " waypoints, " +
               std::to_string(path_length_m(world->waypoints)) +
               " m; the look-alikes are the hand path's)";
    }
    const std::optional<size_t> unique = first_unique_step(*world, config.layout);
    // The path's own scans; --steps-between adds scans between them.
    const size_t scan = unique ? *unique * static_cast<size_t>(config.steps_between + 1) : 0;
    unique_note = unique ? "first unique observation at scan " + std::to_string(scan) +
                               " (no look-alike explains the scans from there on)"
                         : "no unique observation: the look-alikes are never ruled out";
  }

  const Result<SimulationResult> sim = run_simulation(config);
  if (!sim.ok()) throw CommandError(sim.error());

  CarmenWriteOptions write_options;
  write_options.comments = {
      describe(options), where,
      "message formats: ODOM, ROBOTLASER1 (one line per laser, same timestamp), TRUEPOS"};
  if (!unique_note.empty()) write_options.comments.push_back(unique_note);
  if (Status s = write_carmen_log(sim->log, options.out_path, write_options); !s.ok()) {
    throw CommandError(s.error());
  }
  if (!options.map_out_path.empty()) {
    // The localizer's map is the unperturbed workspace: the perturbed one is the world.
    if (Status s = save_wall_map_yaml(options.map_out_path, config.workspace); !s.ok()) {
      throw CommandError(s.error());
    }
  }
  if (!options.truth_out_path.empty()) {
    Trajectory truth;
    truth.reserve(sim->log.scans.size());
    for (const LogScan& s : sim->log.scans) truth.push_back({s.timestamp_s, *s.true_pose});
    if (Status s = write_tum_trajectory(truth, options.truth_out_path); !s.ok()) {
      throw CommandError(s.error());
    }
  }
  std::printf("wrote %zu scans (lasers per scan: %zu) to %s%s%s%s%s\n", sim->log.scans.size(),
              config.layout.lasers.size(), options.out_path.c_str(),
              options.map_out_path.empty() ? "" : ", map to ", options.map_out_path.c_str(),
              options.truth_out_path.empty() ? "" : ", truth to ", options.truth_out_path.c_str());
  if (!unique_note.empty()) std::printf("%s\n", unique_note.c_str());
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "Simulate the paper's experiment: a CARMEN log with ground truth (+ map)");
  command->add_option("--out", options->out_path, "Write the CARMEN log here")->required();
  std::string names;
  for (const std::string& name : world_names()) names += (names.empty() ? "" : ", ") + name;
  CLI::Option* world = command->add_option(
      "--world", options->world,
      "Simulate this world with repeated structure and drive its path: " + names);
  command
      ->add_option("--random-path", options->random_path,
                   "With --world: drive the random path of this seed through the world "
                   "(straight legs, turns on the spot, about the hand path's length) instead of "
                   "its hand-drawn path")
      ->check(whole_number_of<uint64_t>())
      ->needs(world);
  command->add_option("--map-out", options->map_out_path,
                      "Write the unperturbed wall map (YAML) here: the bundled room or the world");
  command->add_option("--truth-out", options->truth_out_path,
                      "Write the ground truth (every scan's true pose) as TUM here");
  command->add_option("--seed", options->seed, "Random seed (same seed, same log)")
      ->check(whole_number_of<uint64_t>());
  command->add_option("--pcl", options->pcl_percent, "LIDAR perturbation pcL, percent (Eq. 5)")
      ->check(CLI::Range(0.0, 99.0));
  command->add_option("--pcc", options->pcc_percent, "Corner perturbation pcc, percent (Eq. 4)")
      ->check(CLI::Range(0.0, 99.0));
  command->add_option("--lasers", options->lasers, "Laser layout")
      ->check(CLI::IsMember({"pepper", "single270", "flaser180"}));
  command
      ->add_option("--poses", options->poses_path,
                   "Path poses, one 'x y theta_deg' per line (default: M1..M7)")
      ->check(CLI::ExistingFile)
      ->excludes(world);
  command
      ->add_option("--steps-between", options->steps_between,
                   "Interpolated scans between consecutive poses")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--obstacle", options->obstacle, "Obstacle in front of the robot")
      ->check(CLI::IsMember({"none", "minor", "medium", "major"}));
  command
      ->add_option("--obstacle-distance", options->obstacle_distance_m,
                   "Obstacle distance ahead of the robot, m")
      ->check(CLI::PositiveNumber);
  command->add_flag("--odom-slip", options->odom_slip, "Add random wheel slip to the odometry");
  command->add_flag("--odom-drift", options->odom_drift,
                    "Add systematic drift (heading bias, scale error) to the odometry");
  command->callback([options] { run_simulate(*options); });
}

}  // namespace psoloc
