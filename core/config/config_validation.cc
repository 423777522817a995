#include "core/config/config_validation.h"

#include <cmath>
#include <cstdint>

#include "core/config/config_schema.h"

namespace psoloc {

namespace {

std::string range_text(const ConfigRow& row) {
  const ConfigRange& r = row.range;
  const std::string lo = format_number(to_display(row, r.min));
  const std::string hi = format_number(to_display(row, r.max));
  if (std::isinf(r.max)) return (r.min_open ? "> " : ">= ") + lo;
  if (std::isinf(r.min)) return (r.max_open ? "< " : "<= ") + hi;
  return std::string("in ") + (r.min_open ? "(" : "[") + lo + ", " + hi + (r.max_open ? ")" : "]");
}

bool in_range(const ConfigRange& r, double v) {
  return (r.min_open ? v > r.min : v >= r.min) && (r.max_open ? v < r.max : v <= r.max);
}

Status check_row(const ConfigRow& row, const LocalizerConfig& config) {
  const ConfigValue value = row.get(config);
  double v = 0.0;
  if (const double* d = std::get_if<double>(&value)) {
    v = *d;
    // Finite in the display unit too: a value that overflows on the way to degrees
    // would be written as inf to YAML and the wire and refused when read back.
    const double shown = to_display(row, v);
    if (!std::isfinite(v) || !std::isfinite(shown))
      return make_error(row.key + " is " + format_number(shown) + ", must be finite");
  } else if (const int64_t* i = std::get_if<int64_t>(&value)) {
    v = static_cast<double>(*i);
  } else if (const uint64_t* u = std::get_if<uint64_t>(&value)) {
    v = static_cast<double>(*u);
  } else {
    return Status::Ok();  // flags and choices cannot hold a bad value
  }
  if (in_range(row.range, v)) return Status::Ok();
  return make_error(row.key + " is " + format_value(to_display(row, value)) + ", must be " +
                    range_text(row));
}

Status rule(bool ok, const std::string& message) { return ok ? Status::Ok() : make_error(message); }

// The rules between fields; everything else is a row's range.
Status check_cross_field(const LocalizerConfig& c) {
  const OptimizerConfig& o = c.optimizer;
  const GlobalSearchConfig& g = c.global;
  // In 64 bits: the int product could overflow.
  const int64_t swarm = int64_t{g.seeds} * int64_t{g.copies_per_seed};
  // The search swarm is a PSO population: the same bounds.
  const ConfigRange& population = find_config_row("optimizer.pso.population")->range;
  for (const Status& s : {
           rule(o.ga.elites < o.ga.population, "optimizer.ga.elites is " +
                                                   std::to_string(o.ga.elites) +
                                                   ", must be < optimizer.ga.population (" +
                                                   std::to_string(o.ga.population) + ")"),
           rule(o.ga.max_mutation_rate >= o.ga.min_mutation_rate,
                "optimizer.ga.max_mutation_rate is " + format_number(o.ga.max_mutation_rate) +
                    ", must be >= optimizer.ga.min_mutation_rate (" +
                    format_number(o.ga.min_mutation_rate) + ")"),
           rule(c.mcl.max_particles >= c.mcl.min_particles,
                "mcl.max_particles is " + std::to_string(c.mcl.max_particles) +
                    ", must be >= mcl.min_particles (" + std::to_string(c.mcl.min_particles) + ")"),
           rule(c.mcl.z_hit + c.mcl.z_rand > 0.0, "mcl.z_hit and mcl.z_rand are both 0"),
           rule(g.seeds <= g.seed_samples, "global.seeds is " + std::to_string(g.seeds) +
                                               ", must be <= global.seed_samples (" +
                                               std::to_string(g.seed_samples) + ")"),
           rule(in_range(population, static_cast<double>(swarm)),
                "global.seeds * global.copies_per_seed is " + std::to_string(swarm) +
                    ", must be in [" + format_number(population.min) + ", " +
                    format_number(population.max) + "] (the search swarm)"),
           rule(g.drop_nats >= g.dominance_nats,
                "global.drop_nats is " + format_number(g.drop_nats) +
                    ", must be >= global.dominance_nats (" + format_number(g.dominance_nats) + ")"),
       }) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

Status validate(const LocalizerConfig& config) {
  for (const ConfigRow& row : config_schema()) {
    if (Status s = check_row(row, config); !s.ok()) return s;
  }
  return check_cross_field(config);
}

}  // namespace psoloc
