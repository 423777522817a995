#pragma once

// GlobalSearchConfig: global localization at building scale (GlobalLocalizer).
// The paper's search (Table 1: 70 particles x 100 iterations over a 4 x 3.2 m room)
// covers ~13 m^2; a building is ~1000x that in (x, y, theta). This scales it up:
// free-space seeding, a large ring-PSO swarm started on the best seeds, distinct
// minima, and multi-hypothesis ALM over successive scans before any pose is called
// verified. Off in a bare GlobalSearchConfig; default_preset() turns it on.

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
  int refine_iterations = 16;  // pattern search per hypothesis per scan
  // Evidence (hypothesis_set.h): each scan adds to every hypothesis the log-likelihood
  // ratio of its fit against the best one's, in nats.
  //  - Residual model: Laplace with a scale common to the scan's beams and unknown
  //    (Jeffreys prior), so a scan at mean residual f has likelihood ~ f^-n and two
  //    places compare by n * ln(f_a / f_b), whatever the noise level.
  //  - evidence_floor_m: fits below this mean truncated residual are all "as good as
  //    the sensor and map allow" (ranges +-5 % at 1-2 m give 2-4 cm mean residual, a
  //    5 cm grid ~1 cm): a near-perfect best (0.001 m in simulation) does not make a
  //    twin at 0.003 m three times worse.
  //  - evidence_beams: n. The beams of one scan are not independent: neighbouring
  //    beams on one wall share its map error, a person hides a run of them, a laser
  //    has one bias. A scan is worth a handful of independent residuals (one per wall
  //    it sees), not its beam count; the points that tell two places apart, a wall
  //    one sees and the other does not, count as at least one (scan_evidence.h;
  //    a scan's points include its beams that returned nothing within range).
  //  - Independent observations (observation_novelty.h): a scan counts as w in
  //    [0, 1], how far its viewpoint is from every recent scan's (odometry frame;
  //    a turn moves it by the scan's median range times the angle) in units of
  //    novelty_cell_m. Its evidence is weighed by w and forgetting runs by w too:
  //    a robot standing still neither gains nor forgets, and a twin whose map fits
  //    one view slightly worse does not lose by repetition. novelty_cell_m: wall
  //    residuals re-read from within a few cm share the map's error (5 cm grid
  //    cells from `map build`, and the SLAM pose error that drew them) and the
  //    estimate's jitter; two grid cells is the smallest move that reads new wall.
  //  - One observation moves a hypothesis' evidence by at most dominance_nats /
  //    evidence_min_scans: a single corrupted scan never decides, and a fix needs
  //    at least evidence_min_scans independent observations.
  //  - evidence_window_scans: older evidence is forgotten with factor 1 - 1/window
  //    per observation, so a set does not freeze on what it saw long ago, and a
  //    symmetric place's random fit differences cannot add up to a verdict. What
  //    the points that tell two places apart said is forgotten only on scans where
  //    such points tell them apart again: a stretch where nothing does (identical
  //    doors after a unique corridor end) has nothing to say against it.
  double evidence_floor_m = 0.03;
  double evidence_beams = 5.0;
  int evidence_min_scans = 3;
  int evidence_window_scans = 20;
  double novelty_cell_m = 0.1;
  // Verdicts, in nats of evidence behind the best: dominance_nats = ln(1000), the
  // best is 1000 times likelier than every other (LOCALIZED possible, else
  // AMBIGUOUS); drop_nats = ln(10^6), a hypothesis that far behind is dropped.
  double dominance_nats = 6.907755278982137;
  double drop_nats = 13.815510557964274;
  // The most one observation may move a hypothesis' evidence (above): a verdict of
  // dominance_nats is never made of fewer than evidence_min_scans of them.
  double observation_cap_nats() const { return dominance_nats / evidence_min_scans; }
  // The fix (first verified pose): the best hypothesis must
  //  - have made evidence_min_scans independent observations (above),
  //  - be pinned down by the scans: on evidence_min_scans consecutive scans (the
  //    one it was found on included, whether it led yet or not) its scan
  //    covariance (pose_covariance.h) puts 3 sigma inside one basin
  //    (separation_m, separation_rad); a pose sliding along a corridor is in no
  //    basin yet, however far it leads; and on each scan of the run, the fix scan
  //    included, no other hypothesis may explain the scan better by more than one
  //    observation may count (scan_agreement.h: a capped, novelty-weighed lead can
  //    outlast scans that each say the opposite, and fix a precise pose in the
  //    wrong basin); the fit and free-space conditions below hold on each scan of
  //    the run too, not only on the fix scan,
  //  - have survived min_searches global searches after the one that found it (a
  //    swarm can miss a twin; each independent search is another chance to find
  //    it). A candidate that is ready but for this gets them at once, on that scan,
  //    not one a scan or at the next scheduled restart,
  //  - be dominant: dominance_nats ahead of every other hypothesis,
  //  - be a good explanation: latest fitness <= max_fix_fitness_m,
  //  - be sure of its pose: the pose fused over its scans (at least
  //    evidence_min_scans since the estimate last started again) within the ALM
  //    margins at three sigma (GlobalLocalizer::precise(); that pose is the fix's).
  int min_searches = 2;
  double max_fix_fitness_m = 0.15;
  //  - be free-space consistent: at most this share of its beams crosses a mapped
  //    wall short of its end (free_space_check.h). The 99th percentile at the
  //    GMapping poses of the public logs: Intel 0.17, ACES 0.15, fr079 0.30 (their
  //    maximum 0.21, 0.15, 0.41); the wrong fr079 fixes it stops: 0.35-0.69.
  //    The same share rules a region out for a re-fix outside where the odometry
  //    puts the last verified pose (GlobalLocalizer::teleports()).
  double max_fix_through_wall_share = 0.3;
  // Failure detection while tracking: every background_search_every_scans scans a
  // global search with background_seed_samples seeds (0 = off) looks for places that
  // explain the scan as well as the track. They join behind the track by drop_nats
  // (its verified history) and are followed like acquisition hypotheses; once the
  // track no longer dominates them all, it is downgraded and acquisition resumes.
  int background_search_every_scans = 10;
  int background_seed_samples = 3000;

  bool operator==(const GlobalSearchConfig&) const = default;
};

Result<GlobalTracker> parse_global_tracker(const std::string& name);
std::string to_string(GlobalTracker tracker);

}  // namespace psoloc
