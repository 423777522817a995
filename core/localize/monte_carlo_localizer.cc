#include "core/localize/monte_carlo_localizer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>

#include "core/fitness/fitness.h"
#include "core/localize/pose_covariance.h"
#include "core/scan/beam_selection.h"

namespace psoloc {

MonteCarloLocalizer::MonteCarloLocalizer(LocalizerConfig config,
                                         std::shared_ptr<const NearestWallDistance> distance,
                                         std::shared_ptr<const SearchSpace> space)
    : config_(config),
      distance_(std::move(distance)),
      space_(std::move(space)),
      rng_(config_.seed) {}

void MonteCarloLocalizer::reset() {
  rng_ = Rng(config_.seed);
  particles_.clear();
  pending_motion_ = Pose2();
  w_slow_ = w_fast_ = 0.0;
  updates_ = 0;
  initialized_ = false;
  ever_converged_ = false;
}

Pose2 MonteCarloLocalizer::random_pose() {
  const Eigen::Vector2d p = space_->sample(rng_);
  return {p.x(), p.y(), normalize_angle(rng_.uniform(-kPi, kPi))};
}

void MonteCarloLocalizer::initialize() {
  const MclConfig& mcl = config_.mcl;
  particles_.assign(static_cast<size_t>(mcl.max_particles), Particle{});
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (Particle& particle : particles_) {
    if (mcl.global_localization) {
      particle.pose = random_pose();
    } else {
      const Pose2& mean = config_.initial_pose;
      particle.pose = {mean.x + rng_.normal(0.0, mcl.initial_std_m),
                       mean.y + rng_.normal(0.0, mcl.initial_std_m),
                       normalize_angle(mean.theta + rng_.normal(0.0, mcl.initial_std_rad))};
    }
    particle.weight = w;
  }
  initialized_ = true;
}

void MonteCarloLocalizer::sensor_update(const Scan& scan) {
  const MclConfig& mcl = config_.mcl;
  BeamSelection selection = config_.beams;
  selection.max_beams_per_laser = mcl.max_beams;
  LikelihoodFieldParams params;
  params.sigma_hit_m = mcl.sigma_hit_m;
  params.z_hit = mcl.z_hit;
  params.z_rand = mcl.z_rand;
  params.max_dist_m = mcl.likelihood_max_dist_m;
  params.range_max_m = 0.0;
  for (const Laser& laser : scan.lasers)
    params.range_max_m = std::max(params.range_max_m, laser.range_max_m);
  if (selection.max_usable_range_m > 0.0)
    params.range_max_m = std::min(params.range_max_m, selection.max_usable_range_m);
  LikelihoodFieldModel model(*distance_, params);
  model.set_points(select_wall_points(scan, selection));
  if (model.point_count() == 0) return;  // nothing to weigh with: keep the weights

  double total = 0.0;
  for (Particle& particle : particles_) {
    particle.weight *= model.weight(particle.pose);
    total += particle.weight;
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (Particle& particle : particles_)
      particle.weight = 1.0 / static_cast<double>(particles_.size());
    return;
  }
  // Running averages of the measurement likelihood (Probabilistic Robotics Table 8.3).
  const double w_avg = total / static_cast<double>(particles_.size());
  for (Particle& particle : particles_) particle.weight /= total;
  w_slow_ = w_slow_ == 0.0 ? w_avg : w_slow_ + mcl.recovery_alpha_slow * (w_avg - w_slow_);
  w_fast_ = w_fast_ == 0.0 ? w_avg : w_fast_ + mcl.recovery_alpha_fast * (w_avg - w_fast_);
}

void MonteCarloLocalizer::resample() {
  const MclConfig& mcl = config_.mcl;
  const double w_diff = w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  // Low-variance (systematic) draw of max_particles, then a shuffle: the KLD limit
  // then takes an unbiased prefix of it (a prefix of the comb itself would cover
  // only the start of the cumulative distribution).
  const auto draw_count = static_cast<size_t>(mcl.max_particles);
  std::vector<Pose2> drawn;
  drawn.reserve(draw_count);
  const double step = 1.0 / static_cast<double>(draw_count);
  const double r = rng_.uniform(0.0, step);
  double cumulative = particles_[0].weight;
  size_t i = 0;
  for (size_t m = 0; m < draw_count; ++m) {
    const double u = r + static_cast<double>(m) * step;
    while (u > cumulative && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
    drawn.push_back(particles_[i].pose);
  }
  for (size_t k = drawn.size(); k > 1; --k) std::swap(drawn[k - 1], drawn[rng_.uniform_index(k)]);

  PoseHistogram histogram(mcl.bin_size_m, mcl.bin_size_rad);
  std::vector<Particle> next;
  next.reserve(draw_count);
  for (const Pose2& pose : drawn) {
    const Pose2 sample = w_diff > 0.0 && rng_.bernoulli(w_diff) ? random_pose() : pose;
    next.push_back({sample, 0.0});
    histogram.add(sample);
    if (static_cast<int>(next.size()) >= kld_sample_limit(histogram.occupied(), mcl.kld_err,
                                                          mcl.kld_z, mcl.min_particles,
                                                          mcl.max_particles)) {
      break;
    }
  }
  const double w = 1.0 / static_cast<double>(next.size());
  for (Particle& particle : next) particle.weight = w;
  particles_ = std::move(next);
  if (w_diff > 0.0) w_slow_ = w_fast_ = 0.0;  // as amcl: restart the averages after injecting
}

void MonteCarloLocalizer::estimate() {
  const MclConfig& mcl = config_.mcl;
  // Clusters: connected components of occupied bins (26-neighbourhood), as amcl.
  using Bin = std::array<int64_t, 3>;
  const auto bin_of = [&](const Pose2& p) {
    return Bin{static_cast<int64_t>(std::floor(p.x / mcl.bin_size_m)),
               static_cast<int64_t>(std::floor(p.y / mcl.bin_size_m)),
               static_cast<int64_t>(std::floor(p.theta / mcl.bin_size_rad))};
  };
  const auto theta_bins = static_cast<int64_t>(std::ceil(2.0 * kPi / mcl.bin_size_rad));
  std::map<Bin, int> cluster_of;
  for (const Particle& particle : particles_) cluster_of.emplace(bin_of(particle.pose), -1);
  int clusters = 0;
  for (auto& [bin, id] : cluster_of) {
    if (id >= 0) continue;
    id = clusters;
    std::deque<Bin> queue{bin};
    while (!queue.empty()) {
      const Bin b = queue.front();
      queue.pop_front();
      for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
          for (int64_t dt = -1; dt <= 1; ++dt) {
            Bin n{b[0] + dx, b[1] + dy, b[2] + dt};
            // The heading wraps: bins -theta_bins/2 - 1 and theta_bins/2 are neighbours.
            const int64_t lo = static_cast<int64_t>(std::floor(-kPi / mcl.bin_size_rad));
            if (n[2] < lo) n[2] += theta_bins;
            if (n[2] >= lo + theta_bins) n[2] -= theta_bins;
            const auto it = cluster_of.find(n);
            if (it == cluster_of.end() || it->second >= 0) continue;
            it->second = clusters;
            queue.push_back(n);
          }
        }
      }
    }
    ++clusters;
  }
  struct Sums {
    double w = 0.0, x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  };
  std::vector<Sums> sums(static_cast<size_t>(clusters));
  Sums all;
  for (const Particle& particle : particles_) {
    const Pose2& p = particle.pose;
    for (Sums* target : {&sums[static_cast<size_t>(cluster_of[bin_of(p)])], &all}) {
      target->w += particle.weight;
      target->x += particle.weight * p.x;
      target->y += particle.weight * p.y;
      target->c += particle.weight * std::cos(p.theta);
      target->s += particle.weight * std::sin(p.theta);
    }
  }
  const Sums& best = *std::max_element(sums.begin(), sums.end(),
                                       [](const Sums& a, const Sums& b) { return a.w < b.w; });
  if (best.w > 0.0) estimate_ = {best.x / best.w, best.y / best.w, std::atan2(best.s, best.c)};
  if (all.w <= 0.0) return;
  const double mx = all.x / all.w, my = all.y / all.w;
  double var = 0.0;
  for (const Particle& particle : particles_) {
    var += particle.weight * ((particle.pose.x - mx) * (particle.pose.x - mx) +
                              (particle.pose.y - my) * (particle.pose.y - my));
  }
  spread_m_ = std::sqrt(var / all.w);
  const double resultant = std::hypot(all.c, all.s) / all.w;
  spread_rad_ = resultant > 0.0 ? std::sqrt(-2.0 * std::log(std::min(1.0, resultant))) : kPi;
}

LocalizationResult MonteCarloLocalizer::process(const Scan& scan, const Pose2& odometry_delta) {
  const auto start = std::chrono::steady_clock::now();
  const MclConfig& mcl = config_.mcl;
  bool update = false;
  if (!initialized_) {
    initialize();
    pending_motion_ = Pose2();
    update = true;  // amcl weighs the first scan at once
  } else {
    pending_motion_ = pending_motion_ * odometry_delta;
    update = pending_motion_.translation_norm() >= mcl.update_min_d_m ||
             std::abs(pending_motion_.theta) >= mcl.update_min_a_rad;
    if (!update) {  // dead-reckon between updates
      covariance_ =
          propagate_covariance(covariance_, estimate_, odometry_delta, config_.mcl.odometry_noise);
      estimate_ = estimate_ * odometry_delta;
    }
  }
  if (update) {
    if (updates_ > 0) {
      for (Particle& particle : particles_) {
        particle.pose = sample_odometry_motion(particle.pose, pending_motion_,
                                               config_.mcl.odometry_noise, rng_);
      }
    }
    pending_motion_ = Pose2();
    sensor_update(scan);
    estimate();
    // The particles' weighted spread around the estimate (before resampling
    // duplicates them).
    std::vector<Pose2> poses;
    std::vector<double> weights;
    poses.reserve(particles_.size());
    weights.reserve(particles_.size());
    for (const Particle& particle : particles_) {
      poses.push_back(particle.pose);
      weights.push_back(particle.weight);
    }
    covariance_ = weighted_pose_covariance(poses, weights, estimate_).value_or(covariance_);
    ++updates_;
    if (updates_ % mcl.resample_interval == 0) resample();
  }

  const bool converged =
      spread_m_ <= mcl.converged_spread_m && spread_rad_ <= mcl.converged_spread_rad;
  ever_converged_ = ever_converged_ || converged;
  LocalizationResult result;
  result.status = converged         ? LocalizationStatus::kLocalized
                  : ever_converged_ ? LocalizationStatus::kUnverified
                                    : LocalizationStatus::kNeedMoreData;
  result.has_pose = ever_converged_;
  result.pose = estimate_;
  if (result.has_pose) result.covariance = covariance_;
  ScanFitness fitness(*distance_, nullptr, config_.fitness);
  fitness.set_points(select_wall_points(scan, config_.beams));
  result.fitness = fitness.evaluate(estimate_);
  result.evaluations = update ? static_cast<int64_t>(particles_.size()) : 0;
  if (config_.record_swarm) {
    for (const Particle& particle : particles_) result.swarm.push_back(particle.pose);
  }
  result.compute_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace psoloc
