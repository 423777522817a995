#pragma once

// HypothesisSet: multi-hypothesis ALM's bookkeeping (issue 10). The places the
// robot may be, each followed through the odometry and re-fitted on every scan,
// each with its accumulated evidence (GlobalSearchConfig: the residual model, the
// floor, the window, the margins). The set only keeps score; the localizer decides
// what a verdict means (GlobalLocalizer: the fix, AMBIGUOUS, failure detection).
//  - update(): every hypothesis is observed on the new scan (moved by the odometry,
//    refined, ALM-checked by the caller); those that fail are gone. Evidence, with
//    w the scan's novelty (observation_novelty.h: the share of new information):
//    E <- (1 - 1/window)^w * E + w * clamp(r, -cap, cap) with r the scan's evidence
//    against the best fit on it (scan_evidence.h: beam by beam where the residuals
//    are known, else n * ln((f_best + floor) / (f + floor))), then shifted so the
//    best is at 0. What the scans told point by point is forgotten only on scans
//    that can tell the place from the leader (tells_apart()): on the others only
//    the whole-scan part (update()). Hypotheses that
//    converged into one basin merge (the better evidence stays), those behind by
//    more than drop_nats are dropped. Best first.
//  - add(): newcomers from a global search join, unless their basin is known, with
//    the evidence of the scan they were found on (uncapped), plus what they would
//    have gathered on the earlier scans (the caller moves each back through the
//    odometry and fits it there: past_evidence()), minus an optional handicap that is
//    never forgotten (a verified track's history: a rival found while tracking must
//    out-fit the track, not merely match it). Without the earlier scans a newcomer
//    that explains the latest scan as well as a long-standing leader would join level
//    with it: a corridor's next identical door, which the robot could not have been
//    at three scans ago, would undo every lead the data had built.
//  - dominant(): the best, when it leads every other by dominance_nats.
// Cost: O(k^2) per update and add for k hypotheses (k <= max_hypotheses).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/localize/global_config.h"
#include "core/localize/hypotheses.h"
#include "core/localize/localizer.h"

namespace psoloc {

struct TrackedHypothesis {
  Pose2 pose;              // map frame, after the latest scan
  double fitness_m = 0.0;  // Eq. (3) (truncated) at `pose` on the latest scan
  // Nats relative to the best (the best is 0, others < 0): the forgetting sum of
  // scan evidence minus the constant handicap it joined with.
  double evidence = 0.0;
  double handicap_nats = 0.0;
  // The part of `evidence` gathered on scans that told this place from the leader
  // point by point (tells_apart(), scan_evidence.h), relative to the leader's: it is
  // forgotten only on such scans (HypothesisSet::update()).
  double told_nats = 0.0;
  int age_scans = 0;  // scans observed since it joined
  int searches_survived = 0;
  double observations = 0.0;  // independent observations since it joined: sum of novelty
  uint64_t id = 0;            // unique within the set's lifetime, to follow one hypothesis
  // Each scan point's residual at `pose` on the latest scan (ScanFitness::residuals),
  // for comparing places beam by beam (scan_evidence.h); empty when not given.
  std::vector<float> residuals;
};

class HypothesisSet {
 public:
  explicit HypothesisSet(const GlobalSearchConfig& config) : config_(config) {}

  // Observes every hypothesis on a new scan: `observe` gets the hypothesis (pose
  // before the odometry step) and returns its new pose and fitness, or nothing when
  // it no longer fits the odometry (the ALM check) and must go. `novelty` in
  // [0, 1]: how much new information the scan brings (observation_novelty.h); it
  // weighs the scan's evidence and its forgetting, and newcomers on this scan
  // (add()) join with it as their observations.
  using Observer = std::function<std::optional<Hypothesis>(const TrackedHypothesis&)>;
  // `residuals`, when given, returns each scan point's residual at a hypothesis'
  // pose on the latest scan (ScanFitness::residuals; empty: none known): the
  // evidence then also compares places point by point (scan_evidence.h).
  using Residuals = std::function<std::vector<float>(const TrackedHypothesis&)>;
  // Each of those points' distance from the robot on the latest scan (a far
  // point's residual is noisier: scan_evidence.h); empty: none known. The first
  // `wall_points` are readings' ends, the rest free rays (scan_evidence.h).
  void set_point_ranges(std::vector<float> ranges,
                        size_t wall_points = std::numeric_limits<size_t>::max()) {
    point_ranges_ = std::move(ranges);
    wall_points_ = wall_points;
  }
  void update(const Observer& observe, double novelty = 1.0, const Residuals& residuals = nullptr);
  // Moves every hypothesis by the odometry without a scan to check it against.
  void move(const Pose2& delta);
  // Newcomers found on the latest scan (fitness on that scan). Each joins with
  // evidence r(fitness) - handicap_nats unless it is in a known basin or would
  // start past drop_nats. Returns the ids given to the newcomers that joined.
  // `history`, when given, returns a newcomer's past_evidence() (<= 0).
  using History = std::function<double(const Hypothesis&)>;
  std::vector<uint64_t> add(const std::vector<Hypothesis>& found, double handicap_nats = 0.0,
                            const History& history = nullptr, const Residuals& residuals = nullptr);
  // A global search ran: every hypothesis has survived one more.
  void count_search();
  void clear() {
    hypotheses_.clear();
    novelty_ = 1.0;
  }

  bool empty() const { return hypotheses_.empty(); }
  size_t size() const { return hypotheses_.size(); }
  const std::vector<TrackedHypothesis>& hypotheses() const { return hypotheses_; }  // best first
  const TrackedHypothesis* find(uint64_t id) const;
  // The best hypothesis when every other is at least dominance_nats behind it (a
  // set of one dominates); nullptr otherwise.
  const TrackedHypothesis* dominant() const;
  // For LocalizationResult::hypotheses: best first, share = exp(E) / sum exp(E).
  std::vector<PoseHypothesis> report() const;

  // The evidence one scan gives a fit f against the scan's best f_best (<= 0),
  // before the per-scan cap: the whole-scan statistic (scan_evidence.h).
  double scan_evidence(double fitness_m, double best_fitness_m) const;
  // The evidence the latest scan gives `h` against `reference`, before the cap:
  // beam by beam when both carry the scan's residuals (scan_evidence.h).
  double scan_evidence(const TrackedHypothesis& h, const TrackedHypothesis& reference) const;

  // A newcomer's fit on one earlier scan, and the best fit the set had on it.
  struct PastFit {
    double fitness_m = 0.0;
    double best_fitness_m = 0.0;
    double novelty = 1.0;  // that scan's
  };
  // What a newcomer would hold now had it been followed since those scans (newest
  // first, the scan before the latest at [0]): each scan's evidence, capped like
  // update()'s and never above the best's (0), weighed by its novelty and
  // forgotten by the observations since (the latest update()'s included). <= 0.
  double past_evidence(const std::vector<PastFit>& newest_first) const;
  // How many earlier scans past_evidence() needs: older ones weigh < 5 % (the
  // forgetting factor to that power).
  size_t history_scans() const;

 private:
  double best_fitness() const;
  const TrackedHypothesis* best_fit() const;  // the lowest fitness on the latest scan
  void settle();                              // shift to best = 0, merge, drop, sort, cap the count

  GlobalSearchConfig config_;
  std::vector<TrackedHypothesis> hypotheses_;
  double novelty_ = 1.0;             // the latest update()'s scan
  std::vector<float> point_ranges_;  // set_point_ranges()
  size_t wall_points_ = std::numeric_limits<size_t>::max();
  uint64_t next_id_ = 1;
};

}  // namespace psoloc
