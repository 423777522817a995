#pragma once

// GlobalSearchConfig: global localization at building scale (GlobalLocalizer).
// The paper's search (Table 1: 70 particles x 100 iterations over a 4 x 3.2 m room)
// covers ~13 m^2; a building is ~1000x that in (x, y, theta). This scales it up:
// free-space seeding, a large ring-PSO swarm started on the best seeds, distinct
// minima, and multi-hypothesis ALM over successive scans before any pose is called
// verified. Off by default; building_preset() turns it on.

#include <string>

#include "core/common/result.h"

namespace psoloc {

// What runs once the global fix is verified.
enum class GlobalTracker {
  kAlm,  // PSO-ALM Algorithm 5 (AlmLocalizer, with the config's tracking window)
  kMcl,  // hybrid: the MCL baseline, started as a Gaussian around the fix
};

struct GlobalSearchConfig {
  bool enabled = false;
  GlobalTracker tracker = GlobalTracker::kAlm;
  // One global search (per restart):
  // 30000 / 100 fixed as many Intel starts as 60000 / 150 (12 of 12) for ~25 % less CPU.
  int seed_samples = 30000;  // random free-space poses scored to seed the swarm
  int seeds = 100;           // best distinct seeds kept (one per 0.5 m x 20 deg bin)
  int copies_per_seed = 3;   // swarm particles per seed, adjacent on the ring
  double seed_jitter_m = 0.2;
  double seed_jitter_rad = 0.05;
  int iterations = 30;  // PSO iterations
  // PSO velocity clamp, m per iteration along the map's longer side; the other
  // dimensions get the same fraction of their width (PsoConfig::max_velocity_fraction).
  double max_velocity_m = 0.4;
  int beams = 60;                      // beams per laser used by the search fitness
  double search_truncate_m = 1.0;      // robust-fitness cap during the search: wider basins
  int search_every_scans = 4;          // a fresh global search (restart) every n scans
  int new_hypotheses_per_search = 12;  // distinct minima of a search that join the tracked set
  double separation_m = 0.5;           // hypotheses closer than both are the same one
  double separation_rad = 0.35;
  // Multi-hypothesis ALM: every tracked hypothesis follows the odometry, is refined on
  // each scan and must pass the ALM check (AlmConfig margins) or it is dropped.
  int max_hypotheses = 40;
  int refine_iterations = 16;    // pattern search per hypothesis per scan
  double score_smoothing = 0.3;  // EMA weight of the newest scan's fitness
  double drop_ratio = 2.5;       // dropped when its score > best * drop_ratio
  // The fix (first verified pose): the best hypothesis must be
  //  - older than min_scans scans and min_travel_m / min_rotation_rad of odometry,
  //  - seen through at least min_searches global searches that found nothing as good,
  //  - unambiguous: every other hypothesis scores > best * ambiguity_ratio,
  //  - a good explanation: score <= max_fix_fitness_m.
  int min_scans = 6;
  double min_travel_m = 1.0;
  double min_rotation_rad = 1.0471975511965976;  // 60 deg of turning counts as well
  int min_searches = 2;
  double ambiguity_ratio = 1.6;
  double max_fix_fitness_m = 0.15;
};

Result<GlobalTracker> parse_global_tracker(const std::string& name);
std::string to_string(GlobalTracker tracker);

// Range checks; messages name the field, e.g. "global.seeds is 0, must be >= 1".
Status validate(const GlobalSearchConfig& config);

}  // namespace psoloc
