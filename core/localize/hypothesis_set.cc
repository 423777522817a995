#include "core/localize/hypothesis_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/localize/scan_evidence.h"

namespace psoloc {
namespace {

bool same_basin(const Pose2& a, const Pose2& b, const GlobalSearchConfig& config) {
  return std::hypot(a.x - b.x, a.y - b.y) < config.separation_m &&
         std::abs(angle_diff(a.theta, b.theta)) < config.separation_rad;
}

}  // namespace

double HypothesisSet::scan_evidence(double fitness_m, double best_fitness_m) const {
  return fit_evidence(config_, fitness_m, best_fitness_m);
}

double HypothesisSet::scan_evidence(const TrackedHypothesis& h,
                                    const TrackedHypothesis& reference) const {
  return psoloc::scan_evidence(config_, h.fitness_m, h.residuals, reference.fitness_m,
                               reference.residuals, point_ranges_, wall_points_);
}

double HypothesisSet::past_evidence(const std::vector<PastFit>& newest_first) const {
  const double cap = config_.observation_cap_nats();
  const double keep = 1.0 - 1.0 / config_.evidence_window_scans;
  double weight = 1.0;
  double later_novelty = novelty_;  // the scan after the one weighed next
  double sum = 0.0;
  for (const PastFit& p : newest_first) {
    weight *= std::pow(keep, later_novelty);
    later_novelty = p.novelty;
    if (!std::isfinite(p.best_fitness_m)) continue;  // nothing was fitted on that scan
    const double r =
        std::isfinite(p.fitness_m) ? scan_evidence(p.fitness_m, p.best_fitness_m) : -cap;
    sum += weight * p.novelty * std::max(std::min(r, 0.0), -cap);
  }
  return sum;
}

size_t HypothesisSet::history_scans() const {
  // Weights below 5 % change a lead by less than its own per-scan noise.
  constexpr double kNegligibleWeight = 0.05;
  const double keep = 1.0 - 1.0 / config_.evidence_window_scans;
  if (keep <= 0.0) return 0;
  return static_cast<size_t>(std::ceil(std::log(kNegligibleWeight) / std::log(keep)));
}

double HypothesisSet::best_fitness() const {
  const TrackedHypothesis* best = best_fit();
  return best != nullptr ? best->fitness_m : std::numeric_limits<double>::infinity();
}

const TrackedHypothesis* HypothesisSet::best_fit() const {
  const TrackedHypothesis* best = nullptr;
  for (const TrackedHypothesis& h : hypotheses_) {
    if (best == nullptr || h.fitness_m < best->fitness_m) best = &h;
  }
  return best;
}

void HypothesisSet::update(const Observer& observe, double novelty, const Residuals& residuals) {
  novelty_ = std::clamp(novelty, 0.0, 1.0);
  std::vector<TrackedHypothesis> kept;
  kept.reserve(hypotheses_.size());
  bool contender_vanished = false;
  for (TrackedHypothesis h : hypotheses_) {
    const std::optional<Hypothesis> seen = observe(h);
    if (!seen || !std::isfinite(seen->fitness)) {  // failed the ALM check
      contender_vanished = contender_vanished || h.evidence > -config_.dominance_nats;
      continue;
    }
    h.pose = seen->pose;
    h.fitness_m = seen->fitness;
    h.residuals = residuals ? residuals(h) : std::vector<float>();
    ++h.age_scans;
    h.observations += novelty_;
    kept.push_back(h);
  }
  // A contender that vanished without being out-scored (its refinement slid, a
  // scan it could not explain) is no evidence for those left: a survivor must
  // outlive fresh searches before it can be called dominant (door corridor, Pepper:
  // 15 equal twins failed one scan's check together and the last one was fixed 6 m
  // off).
  if (contender_vanished) {
    for (TrackedHypothesis& h : kept) h.searches_survived = 0;
  }
  hypotheses_ = std::move(kept);
  if (hypotheses_.empty()) return;
  const TrackedHypothesis best = *best_fit();
  // Still in evidence order: the leader is at 0, every other's evidence (and its
  // told part) is its gap to the leader.
  const TrackedHypothesis leader = hypotheses_.front();
  const double cap = config_.observation_cap_nats();
  const double keep = std::pow(1.0 - 1.0 / config_.evidence_window_scans, novelty_);
  // Each one's evidence on this scan against the best fit. Beam by beam a place
  // may out-score the best fit on the points that tell them apart (r > 0).
  std::vector<double> scan_r;
  scan_r.reserve(hypotheses_.size());
  for (const TrackedHypothesis& h : hypotheses_) {
    scan_r.push_back(std::clamp(scan_evidence(h, best), -cap, cap));
  }
  const double leader_r = scan_r.front();
  for (size_t i = 0; i < hypotheses_.size(); ++i) {
    TrackedHypothesis& h = hypotheses_[i];
    const double r = scan_r[i];
    // Only the scans' part is forgotten; the handicap stays.
    // The gap to the leader moves by what the scan says of the one against the
    // other, whichever of them fits it best. A scan on which no point tells the
    // two apart can neither confirm nor undo what earlier scans' points told: it
    // forgets only the whole-scan part, whose small differences the forgetting
    // keeps from adding up (a symmetric place's random fits). Forgotten on every
    // scan, the door corridor's lead from its chamfered end was taken back on the
    // way back past identical doors (Pepper +-5 %: 6.3 of 6.9 nats at the
    // turn-around, 1.1 later).
    const double step = novelty_ * (r - leader_r);
    double told = h.told_nats;
    double untold = h.evidence + h.handicap_nats - told;
    if (tells_apart(config_, h.residuals, leader.residuals)) {
      told = keep * told + step;
      untold = keep * untold;
    } else {
      untold = keep * untold + step;
    }
    h.told_nats = told;
    h.evidence = told + untold - h.handicap_nats;
  }
  settle();
}

void HypothesisSet::move(const Pose2& delta) {
  for (TrackedHypothesis& h : hypotheses_) h.pose = h.pose * delta;
}

std::vector<uint64_t> HypothesisSet::add(const std::vector<Hypothesis>& found, double handicap_nats,
                                         const History& history, const Residuals& residuals) {
  std::vector<Hypothesis> sorted;
  for (const Hypothesis& h : found) {
    if (std::isfinite(h.fitness)) sorted.push_back(h);
  }
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.fitness < b.fitness; });
  std::vector<uint64_t> joined;
  if (sorted.empty()) return joined;
  // Judged against the set's best fit on the same scan; an empty set against the
  // best newcomer.
  TrackedHypothesis reference;
  if (hypotheses_.empty()) {
    reference.pose = sorted.front().pose;
    reference.fitness_m = sorted.front().fitness;
    if (residuals) reference.residuals = residuals(reference);
  } else {
    reference = *best_fit();
  }
  for (const Hypothesis& h : sorted) {
    const bool known = std::any_of(
        hypotheses_.begin(), hypotheses_.end(),
        [&](const TrackedHypothesis& t) { return same_basin(t.pose, h.pose, config_); });
    if (known) continue;
    TrackedHypothesis t;
    t.pose = h.pose;
    t.fitness_m = h.fitness;
    if (residuals) t.residuals = residuals(t);
    t.handicap_nats = handicap_nats;
    t.observations = novelty_;
    t.evidence = novelty_ * scan_evidence(t, reference) - handicap_nats;
    if (t.evidence < -config_.drop_nats) continue;
    if (history) t.evidence += history(h);
    if (t.evidence < -config_.drop_nats) continue;
    t.id = next_id_++;
    joined.push_back(t.id);
    hypotheses_.push_back(t);
  }
  settle();
  // A newcomer may have been cut by the count limit.
  std::erase_if(joined, [this](uint64_t id) { return find(id) == nullptr; });
  return joined;
}

void HypothesisSet::count_search() {
  for (TrackedHypothesis& h : hypotheses_) ++h.searches_survived;
}

void HypothesisSet::settle() {
  if (hypotheses_.empty()) return;
  const TrackedHypothesis& top =
      *std::max_element(hypotheses_.begin(), hypotheses_.end(),
                        [](const TrackedHypothesis& a, const TrackedHypothesis& b) {
                          return a.evidence < b.evidence;
                        });
  const double top_evidence = top.evidence;
  const double top_told = top.told_nats;
  for (TrackedHypothesis& h : hypotheses_) {
    h.evidence -= top_evidence;
    h.told_nats -= top_told;
  }
  // Best first; on equal evidence the better fit, then the older.
  std::stable_sort(hypotheses_.begin(), hypotheses_.end(),
                   [](const TrackedHypothesis& a, const TrackedHypothesis& b) {
                     if (a.evidence != b.evidence) return a.evidence > b.evidence;
                     if (a.fitness_m != b.fitness_m) return a.fitness_m < b.fitness_m;
                     return a.age_scans > b.age_scans;
                   });
  // Two hypotheses that converged into one basin are one: the better one stays.
  std::vector<TrackedHypothesis> kept;
  for (const TrackedHypothesis& h : hypotheses_) {
    if (h.evidence < -config_.drop_nats) break;  // sorted: the rest are further behind
    if (static_cast<int>(kept.size()) >= config_.max_hypotheses) break;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const TrackedHypothesis& k) {
      return same_basin(k.pose, h.pose, config_);
    });
    if (!duplicate) kept.push_back(h);
  }
  hypotheses_ = std::move(kept);
}

const TrackedHypothesis* HypothesisSet::find(uint64_t id) const {
  for (const TrackedHypothesis& h : hypotheses_) {
    if (h.id == id) return &h;
  }
  return nullptr;
}

const TrackedHypothesis* HypothesisSet::dominant() const {
  if (hypotheses_.empty()) return nullptr;
  if (hypotheses_.size() == 1) return &hypotheses_.front();
  // Sorted and shifted: the best is at 0, the runner-up second.
  if (hypotheses_.front().evidence - hypotheses_[1].evidence < config_.dominance_nats) {
    return nullptr;
  }
  return &hypotheses_.front();
}

std::vector<PoseHypothesis> HypothesisSet::report() const {
  std::vector<PoseHypothesis> out;
  double total = 0.0;
  for (const TrackedHypothesis& h : hypotheses_) total += std::exp(h.evidence);
  for (const TrackedHypothesis& h : hypotheses_) {
    PoseHypothesis p;
    p.pose = h.pose;
    p.evidence = h.evidence;
    p.share = total > 0.0 ? std::exp(h.evidence) / total : 0.0;
    out.push_back(p);
  }
  return out;
}

}  // namespace psoloc
