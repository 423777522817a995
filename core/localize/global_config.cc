#include "core/localize/global_config.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "core/common/field_rule.h"

namespace psoloc {

Result<GlobalTracker> parse_global_tracker(const std::string& name) {
  if (name == "alm") return GlobalTracker::kAlm;
  if (name == "mcl") return GlobalTracker::kMcl;
  return make_error("unknown global tracker '" + name + "' (expected alm or mcl)");
}

std::string to_string(GlobalTracker tracker) {
  return tracker == GlobalTracker::kAlm ? "alm" : "mcl";
}

Status validate(const GlobalSearchConfig& c) {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  // In 64 bits: both factors may be any int here (checked below), and their int
  // product would overflow.
  const int64_t swarm = int64_t{c.seeds} * int64_t{c.copies_per_seed};
  const std::initializer_list<Status> checks = {
      require_rule(c.seed_samples >= 1 && c.seed_samples <= 10'000'000, "global.seed_samples",
                   c.seed_samples, "in [1, 10000000]"),
      require_rule(c.seeds >= 1 && c.seeds <= c.seed_samples, "global.seeds", c.seeds,
                   "in [1, seed_samples]"),
      require_rule(c.copies_per_seed >= 1 && c.copies_per_seed <= 100, "global.copies_per_seed",
                   c.copies_per_seed, "in [1, 100]"),
      require_rule(swarm >= 2 && swarm <= 100000, "global.seeds * global.copies_per_seed",
                   static_cast<double>(swarm), "in [2, 100000]"),
      require_rule(nonneg(c.seed_jitter_m), "global.seed_jitter_m", c.seed_jitter_m, ">= 0"),
      require_rule(nonneg(c.seed_jitter_rad), "global.seed_jitter_rad", c.seed_jitter_rad, ">= 0"),
      require_rule(c.iterations >= 0 && c.iterations <= 10000, "global.iterations", c.iterations,
                   "in [0, 10000]"),
      require_rule(pos(c.max_velocity_m), "global.max_velocity_m", c.max_velocity_m, "> 0"),
      require_rule(c.beams >= 0, "global.beams", c.beams, ">= 0"),
      require_rule(nonneg(c.search_truncate_m), "global.search_truncate_m", c.search_truncate_m,
                   ">= 0"),
      require_rule(c.search_every_scans >= 1, "global.search_every_scans", c.search_every_scans,
                   ">= 1"),
      require_rule(c.new_hypotheses_per_search >= 1, "global.new_hypotheses_per_search",
                   c.new_hypotheses_per_search, ">= 1"),
      require_rule(pos(c.separation_m), "global.separation_m", c.separation_m, "> 0"),
      require_rule(pos(c.separation_rad), "global.separation_rad", c.separation_rad, "> 0"),
      require_rule(c.max_hypotheses >= 1 && c.max_hypotheses <= 10000, "global.max_hypotheses",
                   c.max_hypotheses, "in [1, 10000]"),
      require_rule(c.refine_iterations >= 0 && c.refine_iterations <= 10000,
                   "global.refine_iterations", c.refine_iterations, "in [0, 10000]"),
      require_rule(pos(c.evidence_floor_m), "global.evidence_floor_m", c.evidence_floor_m, "> 0"),
      require_rule(pos(c.evidence_beams), "global.evidence_beams", c.evidence_beams, "> 0"),
      require_rule(c.evidence_min_scans >= 1 && c.evidence_min_scans <= 1000,
                   "global.evidence_min_scans", c.evidence_min_scans, "in [1, 1000]"),
      require_rule(c.evidence_window_scans >= 1 && c.evidence_window_scans <= 100000,
                   "global.evidence_window_scans", c.evidence_window_scans, "in [1, 100000]"),
      require_rule(pos(c.dominance_nats), "global.dominance_nats", c.dominance_nats, "> 0"),
      require_rule(std::isfinite(c.drop_nats) && c.drop_nats >= c.dominance_nats,
                   "global.drop_nats", c.drop_nats, ">= global.dominance_nats"),
      require_rule(c.background_search_every_scans >= 1, "global.background_search_every_scans",
                   c.background_search_every_scans, ">= 1"),
      require_rule(c.background_seed_samples >= 0 && c.background_seed_samples <= 10'000'000,
                   "global.background_seed_samples", c.background_seed_samples, "in [0, 10000000]"),
      require_rule(c.min_scans >= 1, "global.min_scans", c.min_scans, ">= 1"),
      require_rule(nonneg(c.min_travel_m), "global.min_travel_m", c.min_travel_m, ">= 0"),
      require_rule(nonneg(c.min_rotation_rad), "global.min_rotation_rad", c.min_rotation_rad,
                   ">= 0"),
      require_rule(c.min_searches >= 1, "global.min_searches", c.min_searches, ">= 1"),
      require_rule(pos(c.max_fix_fitness_m), "global.max_fix_fitness_m", c.max_fix_fitness_m,
                   "> 0"),
  };
  for (const Status& s : checks) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace psoloc
