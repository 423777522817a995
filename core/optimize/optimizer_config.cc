#include "core/optimize/optimizer_config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <string_view>
#include <utility>

#include "core/optimize/genetic_algorithm.h"
#include "core/optimize/golden_eagle.h"
#include "core/optimize/particle_swarm.h"

namespace psoloc {
namespace {

std::string number(double value) {
  std::string text = std::to_string(value);
  // std::to_string prints 6 decimals; trim the trailing zeros for readable messages.
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

// Built with append: `"literal" + std::string` trips GCC 12's -Wrestrict false
// positive under -O3 -Werror.
Error out_of_range(std::string_view field, double value, std::string_view requirement) {
  std::string text = "optimizer.";
  text.append(field).append(" is ").append(number(value)).append(", must be ").append(requirement);
  return make_error(std::move(text));
}

bool finite_at_least(double value, double minimum) {
  return std::isfinite(value) && value >= minimum;
}

}  // namespace

Result<OptimizerKind> parse_optimizer_kind(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "pso") return OptimizerKind::kPso;
  if (lower == "ga") return OptimizerKind::kGa;
  if (lower == "geo") return OptimizerKind::kGeo;
  if (lower == "odometry") return OptimizerKind::kOdometry;
  if (lower == "mcl") return OptimizerKind::kMcl;
  std::string text = "optimizer.kind '";
  text.append(name).append("' is unknown, must be one of pso, ga, geo, odometry, mcl");
  return make_error(std::move(text));
}

std::string to_string(OptimizerKind kind) {
  switch (kind) {
    case OptimizerKind::kPso:
      return "pso";
    case OptimizerKind::kGa:
      return "ga";
    case OptimizerKind::kGeo:
      return "geo";
    case OptimizerKind::kOdometry:
      return "odometry";
    case OptimizerKind::kMcl:
      return "mcl";
  }
  return "unknown";
}

Status validate(const StoppingCriteria& stopping) {
  if (stopping.max_iterations < 1) {
    return out_of_range("stopping.max_iterations", stopping.max_iterations, ">= 1");
  }
  if (stopping.stall_iterations < 0) {
    return out_of_range("stopping.stall_iterations", stopping.stall_iterations,
                        ">= 0 (0 = no early stop)");
  }
  if (!finite_at_least(stopping.stall_tolerance, 0.0)) {
    return out_of_range("stopping.stall_tolerance", stopping.stall_tolerance, "finite and >= 0");
  }
  return Status::Ok();
}

Status validate(const PsoConfig& config) {
  if (config.population < 2) return out_of_range("pso.population", config.population, ">= 2");
  if (!std::isfinite(config.inertia)) return out_of_range("pso.inertia", config.inertia, "finite");
  if (!finite_at_least(config.cognitive, 0.0))
    return out_of_range("pso.cognitive", config.cognitive, ">= 0");
  if (!finite_at_least(config.social, 0.0))
    return out_of_range("pso.social", config.social, ">= 0");
  if (!finite_at_least(config.neighborhood, 0.0)) {
    return out_of_range("pso.neighborhood", config.neighborhood, ">= 0");
  }
  if (config.neighborhood_radius < 0) {
    return out_of_range("pso.neighborhood_radius", config.neighborhood_radius, ">= 0");
  }
  if (!(std::isfinite(config.max_velocity_fraction) && config.max_velocity_fraction > 0.0)) {
    return out_of_range("pso.max_velocity_fraction", config.max_velocity_fraction,
                        "finite and > 0");
  }
  return Status::Ok();
}

Status validate(const GaConfig& config) {
  if (config.population < 2) return out_of_range("ga.population", config.population, ">= 2");
  if (config.bits_per_gene < 1 || config.bits_per_gene > 32) {
    return out_of_range("ga.bits_per_gene", config.bits_per_gene, "in [1, 32]");
  }
  if (!(config.crossover_rate >= 0.0 && config.crossover_rate <= 1.0)) {
    return out_of_range("ga.crossover_rate", config.crossover_rate, "in [0, 1]");
  }
  if (config.elites < 0 || config.elites >= config.population) {
    return out_of_range("ga.elites", config.elites, "in [0, ga.population - 1]");
  }
  if (!(config.min_mutation_rate >= 0.0 && config.min_mutation_rate <= 1.0)) {
    return out_of_range("ga.min_mutation_rate", config.min_mutation_rate, "in [0, 1]");
  }
  if (!(config.max_mutation_rate >= config.min_mutation_rate && config.max_mutation_rate <= 1.0)) {
    return out_of_range("ga.max_mutation_rate", config.max_mutation_rate,
                        "in [ga.min_mutation_rate, 1]");
  }
  if (!(config.initial_mutation_rate >= 0.0 && config.initial_mutation_rate <= 1.0)) {
    return out_of_range("ga.initial_mutation_rate", config.initial_mutation_rate, "in [0, 1]");
  }
  if (!finite_at_least(config.mutation_factor, 1.0)) {
    return out_of_range("ga.mutation_factor", config.mutation_factor, "finite and >= 1");
  }
  return Status::Ok();
}

Status validate(const GeoConfig& config) {
  if (config.population < 2) return out_of_range("geo.population", config.population, ">= 2");
  const std::pair<const char*, double> propensities[] = {
      {"geo.attack_propensity_initial", config.attack_propensity_initial},
      {"geo.attack_propensity_final", config.attack_propensity_final},
      {"geo.cruise_propensity_initial", config.cruise_propensity_initial},
      {"geo.cruise_propensity_final", config.cruise_propensity_final},
  };
  for (const auto& [field, value] : propensities) {
    if (!finite_at_least(value, 0.0)) return out_of_range(field, value, "finite and >= 0");
  }
  return Status::Ok();
}

Status validate(const OptimizerConfig& config) {
  if (Status status = validate(config.stopping); !status.ok()) return status;
  switch (config.kind) {
    case OptimizerKind::kPso:
      return validate(config.pso);
    case OptimizerKind::kGa:
      return validate(config.ga);
    case OptimizerKind::kGeo:
      return validate(config.geo);
    case OptimizerKind::kOdometry:
    case OptimizerKind::kMcl:
      return Status::Ok();
  }
  return make_error("optimizer.kind is not a known OptimizerKind");
}

Result<std::unique_ptr<Optimizer>> make_optimizer(const OptimizerConfig& config) {
  if (Status status = validate(config); !status.ok()) return make_error(status.error());
  switch (config.kind) {
    case OptimizerKind::kPso:
      return std::unique_ptr<Optimizer>(
          std::make_unique<ParticleSwarm>(config.pso, config.stopping));
    case OptimizerKind::kGa:
      return std::unique_ptr<Optimizer>(
          std::make_unique<GeneticAlgorithm>(config.ga, config.stopping));
    case OptimizerKind::kGeo:
      return std::unique_ptr<Optimizer>(std::make_unique<GoldenEagle>(config.geo, config.stopping));
    case OptimizerKind::kOdometry:
      return make_error(
          "optimizer.kind 'odometry' is dead reckoning, not a search: use OdometryLocalizer");
    case OptimizerKind::kMcl:
      return make_error(
          "optimizer.kind 'mcl' is a particle filter, not a search: use MonteCarloLocalizer");
  }
  return make_error("optimizer.kind is not a known OptimizerKind");
}

}  // namespace psoloc
