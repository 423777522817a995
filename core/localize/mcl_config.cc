#include "core/localize/mcl_config.h"

#include "core/common/field_rule.h"

#include <cmath>
#include <string>

namespace psoloc {
namespace {

Status require(bool ok, const char* field, double value, const char* rule) {
  return require_rule(ok, std::string("mcl.") + field, value, rule);
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Status validate(const MclConfig& c) {
  for (const Status& s : {
           require(c.min_particles >= 1, "min_particles", c.min_particles, ">= 1"),
           require(c.max_particles >= c.min_particles && c.max_particles <= 1000000,
                   "max_particles", c.max_particles, "in [min_particles, 1000000]"),
           require(positive(c.kld_err), "kld_err", c.kld_err, "> 0"),
           require(positive(c.kld_z), "kld_z", c.kld_z, "> 0"),
           require(positive(c.bin_size_m), "bin_size_m", c.bin_size_m, "> 0"),
           require(positive(c.bin_size_rad), "bin_size_deg", c.bin_size_rad, "> 0"),
           require(non_negative(c.alpha1), "alpha1", c.alpha1, ">= 0"),
           require(non_negative(c.alpha2), "alpha2", c.alpha2, ">= 0"),
           require(non_negative(c.alpha3), "alpha3", c.alpha3, ">= 0"),
           require(non_negative(c.alpha4), "alpha4", c.alpha4, ">= 0"),
           require(non_negative(c.update_min_d_m), "update_min_d_m", c.update_min_d_m, ">= 0"),
           require(non_negative(c.update_min_a_rad), "update_min_a_deg", c.update_min_a_rad,
                   ">= 0"),
           require(c.resample_interval >= 1, "resample_interval", c.resample_interval, ">= 1"),
           require(c.recovery_alpha_slow >= 0.0 && c.recovery_alpha_slow <= 1.0,
                   "recovery_alpha_slow", c.recovery_alpha_slow, "in [0, 1]"),
           require(c.recovery_alpha_fast >= 0.0 && c.recovery_alpha_fast <= 1.0,
                   "recovery_alpha_fast", c.recovery_alpha_fast, "in [0, 1]"),
           require(c.max_beams >= 1, "max_beams", c.max_beams, ">= 1"),
           require(positive(c.sigma_hit_m), "sigma_hit_m", c.sigma_hit_m, "> 0"),
           require(non_negative(c.z_hit), "z_hit", c.z_hit, ">= 0"),
           require(non_negative(c.z_rand), "z_rand", c.z_rand, ">= 0"),
           require(c.z_hit + c.z_rand > 0.0, "z_hit", c.z_hit, "> 0 when z_rand is 0"),
           require(positive(c.likelihood_max_dist_m), "likelihood_max_dist_m",
                   c.likelihood_max_dist_m, "> 0"),
           require(non_negative(c.initial_std_m), "initial_std_m", c.initial_std_m, ">= 0"),
           require(non_negative(c.initial_std_rad), "initial_std_deg", c.initial_std_rad, ">= 0"),
           require(positive(c.converged_spread_m), "converged_spread_m", c.converged_spread_m,
                   "> 0"),
           require(positive(c.converged_spread_rad), "converged_spread_deg", c.converged_spread_rad,
                   "> 0"),
       }) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace psoloc
