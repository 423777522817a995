#pragma once

// MonteCarloLocalizer: the particle filter baseline (OptimizerKind::kMcl), shaped
// like nav2_amcl with its defaults (MclConfig): likelihood-field sensor model,
// differential-drive odometry motion model, KLD-adaptive low-variance resampling,
// update gating on motion, augmented-MCL random injection, and global localization
// from particles uniform over the free space.
//
// Status mapping: kNeedMoreData (has_pose false) until the particle spread falls
// below MclConfig::converged_spread_m / _rad; then kLocalized while it stays there,
// and kUnverified (best cluster, has_pose true) whenever it has converged before
// but is spread out again. It never reports kLost: recovery is the random
// injection, as in amcl. Seeded and deterministic.

#include <memory>
#include <vector>

#include "core/common/random.h"
#include "core/distance/nearest_wall_distance.h"
#include "core/localize/kld_sampling.h"
#include "core/localize/likelihood_field_model.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "core/localize/odometry_motion_model.h"
#include "core/map/search_space.h"

namespace psoloc {

struct Particle {
  Pose2 pose;
  double weight = 0.0;
};

class MonteCarloLocalizer final : public Localizer {
 public:
  // config.mcl must be valid (validate(MclConfig)); make_localizer checks it.
  MonteCarloLocalizer(LocalizerConfig config, std::shared_ptr<const NearestWallDistance> distance,
                      std::shared_ptr<const SearchSpace> space);

  LocalizationResult process(const Scan& scan, const Pose2& odometry_delta) override;
  void reset() override;

  const std::vector<Particle>& particles() const { return particles_; }
  int filter_updates() const { return updates_; }
  // Weighted spread of the set at the last filter update (see MclConfig::converged_spread_m).
  double spread_m() const { return spread_m_; }
  double spread_rad() const { return spread_rad_; }

 private:
  void initialize();
  Pose2 random_pose();
  void sensor_update(const Scan& scan);
  void resample();
  // Mean of the heaviest cluster of occupied histogram bins (amcl's pf_cluster_stats),
  // and the spread of the whole set.
  void estimate();

  LocalizerConfig config_;
  std::shared_ptr<const NearestWallDistance> distance_;
  std::shared_ptr<const SearchSpace> space_;
  Rng rng_;
  std::vector<Particle> particles_;
  Pose2 pending_motion_;  // odometry since the last filter update
  Pose2 estimate_;
  PoseCovariance covariance_ = PoseCovariance::Zero();  // of estimate_
  double spread_m_ = 0.0;
  double spread_rad_ = 0.0;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
  int updates_ = 0;
  bool initialized_ = false;
  bool ever_converged_ = false;
};

}  // namespace psoloc
