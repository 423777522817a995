#include "core/localize/odometry_noise_scale.h"

#include <algorithm>

namespace psoloc {

void OdometryNoiseScale::add(double observed, double without_noise, double per_scale) {
  if (!(per_scale > 0.0)) return;
  excess_ += observed - without_noise;
  per_scale_ += per_scale;
}

double OdometryNoiseScale::scale() const {
  return per_scale_ > 0.0 ? std::max(0.0, excess_ / per_scale_) : 1.0;
}

void OdometryNoiseScale::reset() { *this = OdometryNoiseScale(); }

}  // namespace psoloc
