#include "core/localize/kld_sampling.h"

#include <algorithm>
#include <cmath>

namespace psoloc {

int kld_sample_limit(int occupied_bins, double err, double z, int min_particles,
                     int max_particles) {
  if (occupied_bins <= 1) return min_particles;
  const double k1 = occupied_bins - 1.0;
  const double b = 2.0 / (9.0 * k1);
  const double x = 1.0 - b + std::sqrt(b) * z;
  const double n = std::ceil(k1 / (2.0 * err) * x * x * x);
  return static_cast<int>(
      std::clamp(n, static_cast<double>(min_particles), static_cast<double>(max_particles)));
}

uint64_t PoseHistogram::key(const Pose2& pose) const {
  const auto ix = static_cast<int64_t>(std::floor(pose.x / bin_size_m_));
  const auto iy = static_cast<int64_t>(std::floor(pose.y / bin_size_m_));
  const auto it = static_cast<int64_t>(std::floor(pose.theta / bin_size_rad_));
  // 24 bits per axis: +-8M bins, far beyond any map at 0.5 m bins.
  const auto pack = [](int64_t v) { return static_cast<uint64_t>(v) & 0xFFFFFFULL; };
  return (pack(ix) << 40) | (pack(iy) << 16) | (pack(it) & 0xFFFFULL);
}

void PoseHistogram::add(const Pose2& pose) { bins_.insert(key(pose)); }

}  // namespace psoloc
