#pragma once

// OdometryNoiseScale: how much of the odometry noise model (mcl.alpha1-4) a track's
// own corrections show. The model's defaults are amcl's 0.2, a particle filter's
// margin and many times a good odometry's error: carried in full, a tracked pose's
// covariance grows along every direction its scans see poorly (tracked NEES ~1 on
// the hand paths, where the simulated odometry is exact). A robot's odometry is
// what it is, so the track measures it: each scan's correction of the prediction
// (TrackedFit::correction_covariance) has E|c|^2 = a + k b, a from the scan and the
// last pose's covariance, b from the model's noise for the step, k the share of the
// model that is real. Matching the sums (covariance matching, as adaptive Kalman
// filters do) gives k = (sum |c|^2 - sum a) / sum b over the track's steps: 1 (the
// model) before the first, never below 0, above 1 when the odometry is worse than
// the model.

namespace psoloc {

class OdometryNoiseScale {
 public:
  // One step: `observed` |c|^2, `without_noise` a (m^2 + rad^2: a metre per radian),
  // `per_scale` b. Steps with b <= 0 (no motion) tell nothing.
  void add(double observed, double without_noise, double per_scale);
  // k; 1 (the model) before any step.
  double scale() const;
  void reset();

 private:
  double excess_ = 0.0;     // sum (|c|^2 - a)
  double per_scale_ = 0.0;  // sum b
};

}  // namespace psoloc
