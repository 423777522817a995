#pragma once

// KLD-adaptive sample size (Fox 2003), as nav2_amcl's pf_resample_limit computes it:
// with k occupied histogram bins, n = (k - 1) / (2 err) * (1 - 2 / (9 (k - 1)) +
// sqrt(2 / (9 (k - 1))) * z)^3, clamped to [min, max]. amcl passes pf_z (0.99) as z
// itself, not the normal quantile of 0.99 (2.33); we keep its behaviour.

#include <cstdint>
#include <unordered_set>

#include "core/geometry/pose2.h"

namespace psoloc {

int kld_sample_limit(int occupied_bins, double err, double z, int min_particles, int max_particles);

// Counts the distinct (x, y, theta) histogram bins of the poses added.
class PoseHistogram {
 public:
  PoseHistogram(double bin_size_m, double bin_size_rad)
      : bin_size_m_(bin_size_m), bin_size_rad_(bin_size_rad) {}
  void add(const Pose2& pose);
  int occupied() const { return static_cast<int>(bins_.size()); }
  void clear() { bins_.clear(); }
  // The bin key of a pose (for clustering).
  uint64_t key(const Pose2& pose) const;

 private:
  double bin_size_m_;
  double bin_size_rad_;
  std::unordered_set<uint64_t> bins_;
};

}  // namespace psoloc
