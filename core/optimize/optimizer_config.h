#pragma once

// Parameters of the paper's optimizers, with Table 1's defaults.

#include <cstdint>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/optimize/optimizer.h"

namespace psoloc {

enum class OptimizerKind {
  kPso,       // Algorithm 1
  kGa,        // adaptive elitist GA, section 2.2.2
  kGeo,       // golden eagle optimizer, Algorithm 3
  kOdometry,  // dead reckoning, the paper's baseline (not an Optimizer: see OdometryLocalizer)
  kMcl,  // particle filter baseline, nav2_amcl-like (not an Optimizer: see MonteCarloLocalizer)
};

struct PsoConfig {
  int population = 70;          // NP
  double inertia = 0.8;         // c0
  double cognitive = 2.1;       // c1, towards the personal best
  double social = 1.1;          // c2, towards the global best
  double neighborhood = 0.8;    // c3, towards the ring-neighbourhood best
  int neighborhood_radius = 1;  // ring: particles i-r .. i+r
  // Velocity clamp per dimension, as a fraction of the box width.
  double max_velocity_fraction = 0.2;

  bool operator==(const PsoConfig&) const = default;
};

struct GaConfig {
  int population = 70;                   // NP
  int bits_per_gene = 16;                // binary encoding of each dimension
  double crossover_rate = 1.0;           // pc
  int elites = 1;                        // E
  double initial_mutation_rate = 0.001;  // pm
  double mutation_factor = 2.0;          // Fm, Eq. (1)
  double min_mutation_rate = 0.001;
  double max_mutation_rate = 0.05;
  // Genes in reflected Gray code instead of plain binary (the paper). Neighbouring
  // values are one bit flip apart (no Hamming cliff at the middle of a dimension),
  // and a periodic dimension's two ends too.
  bool gray_code = false;

  bool operator==(const GaConfig&) const = default;
};

struct GeoConfig {
  int population = 70;                     // NP
  double attack_propensity_initial = 2.0;  // pa
  double attack_propensity_final = 2.0;
  double cruise_propensity_initial = 0.5;  // pc
  double cruise_propensity_final = 0.5;

  bool operator==(const GeoConfig&) const = default;
};

struct OptimizerConfig {
  OptimizerKind kind = OptimizerKind::kPso;
  StoppingCriteria stopping;  // Ni = 100 by default
  PsoConfig pso;
  GaConfig ga;
  GeoConfig geo;

  bool operator==(const OptimizerConfig&) const = default;
};

Result<OptimizerKind> parse_optimizer_kind(const std::string& name);
std::string to_string(OptimizerKind kind);

// Range checks. Messages name the field as it appears in a LocalizerConfig,
// e.g. "optimizer.pso.population is 0, must be >= 2".
Status validate(const StoppingCriteria& stopping);
Status validate(const PsoConfig& config);
Status validate(const GaConfig& config);
Status validate(const GeoConfig& config);
// Checks `stopping` and the config of the selected kind only (kOdometry: stopping only).
Status validate(const OptimizerConfig& config);

// PSO, GA or GEO; an error for kOdometry (it is not a search) or a config that
// fails validate().
Result<std::unique_ptr<Optimizer>> make_optimizer(const OptimizerConfig& config);

}  // namespace psoloc
