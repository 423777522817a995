#include "core/io/localizer_config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <variant>
#include <vector>

#include "core/common/close_matches.h"
#include "core/common/parse_number.h"

namespace psoloc {

namespace {

// One settable key of the YAML file. Angles are degrees in YAML (`_deg` keys) and
// radians in LocalizerConfig; `scale` converts YAML -> struct.
struct Field {
  enum class Kind { kDouble, kInt, kBool, kText };
  Kind kind;
  std::function<double&(LocalizerConfig&)> real;  // kDouble
  std::function<int&(LocalizerConfig&)> integer;  // kInt
  std::function<bool&(LocalizerConfig&)> flag;    // kBool
  // kText: parse text into the config / print it back.
  std::function<Status(LocalizerConfig&, const std::string&)> parse_text;
  std::function<std::string(const LocalizerConfig&)> print_text;
  double scale = 1.0;
};

Field real(std::function<double&(LocalizerConfig&)> f, double scale = 1.0) {
  Field field{Field::Kind::kDouble, std::move(f), {}, {}, {}, {}, scale};
  return field;
}
Field integer(std::function<int&(LocalizerConfig&)> f) {
  return Field{Field::Kind::kInt, {}, std::move(f), {}, {}, {}, 1.0};
}
Field flag(std::function<bool&(LocalizerConfig&)> f) {
  return Field{Field::Kind::kBool, {}, {}, std::move(f), {}, {}, 1.0};
}
template <typename E>
Field enumeration(std::function<E&(LocalizerConfig&)> f,
                  std::function<Result<E>(const std::string&)> parse,
                  std::function<std::string(E)> print) {
  Field field{Field::Kind::kText, {}, {}, {}, {}, {}, 1.0};
  field.parse_text = [f, parse](LocalizerConfig& c, const std::string& text) -> Status {
    Result<E> value = parse(text);
    if (!value.ok()) return make_error(value.error());
    f(c) = *value;
    return Status::Ok();
  };
  field.print_text = [f, print](const LocalizerConfig& c) {
    return print(f(const_cast<LocalizerConfig&>(c)));  // read-only use
  };
  return field;
}

constexpr double kDeg = kPi / 180.0;

// Every key, by dotted path. Ordered, so to_yaml prints a stable file.
const std::map<std::string, Field>& fields() {
  using C = LocalizerConfig;
  static const std::map<std::string, Field> table = {
      {"seed", Field{Field::Kind::kText,
                     {},
                     {},
                     {},
                     [](C& c, const std::string& t) -> Status {
                       // stoull would take "-3" as 18446744073709551613.
                       Result<uint64_t> seed = parse_unsigned(t, "value");
                       if (!seed.ok()) return make_error(seed.error());
                       c.seed = *seed;
                       return Status::Ok();
                     },
                     [](const C& c) { return std::to_string(c.seed); },
                     1.0}},
      {"record_swarm", flag([](C& c) -> bool& { return c.record_swarm; })},
      {"initial_pose.x_m", real([](C& c) -> double& { return c.initial_pose.x; })},
      {"initial_pose.y_m", real([](C& c) -> double& { return c.initial_pose.y; })},
      {"initial_pose.theta_deg", real([](C& c) -> double& { return c.initial_pose.theta; }, kDeg)},
      {"optimizer.kind", enumeration<OptimizerKind>(
                             [](C& c) -> OptimizerKind& { return c.optimizer.kind; },
                             parse_optimizer_kind, [](OptimizerKind k) { return to_string(k); })},
      {"optimizer.iterations",
       integer([](C& c) -> int& { return c.optimizer.stopping.max_iterations; })},
      {"optimizer.early_stop_iterations",
       integer([](C& c) -> int& { return c.optimizer.stopping.stall_iterations; })},
      {"optimizer.early_stop_tolerance",
       real([](C& c) -> double& { return c.optimizer.stopping.stall_tolerance; })},
      {"optimizer.pso.population",
       integer([](C& c) -> int& { return c.optimizer.pso.population; })},
      {"optimizer.pso.inertia", real([](C& c) -> double& { return c.optimizer.pso.inertia; })},
      {"optimizer.pso.cognitive", real([](C& c) -> double& { return c.optimizer.pso.cognitive; })},
      {"optimizer.pso.social", real([](C& c) -> double& { return c.optimizer.pso.social; })},
      {"optimizer.pso.neighborhood",
       real([](C& c) -> double& { return c.optimizer.pso.neighborhood; })},
      {"optimizer.pso.neighborhood_radius",
       integer([](C& c) -> int& { return c.optimizer.pso.neighborhood_radius; })},
      {"optimizer.pso.max_velocity_fraction",
       real([](C& c) -> double& { return c.optimizer.pso.max_velocity_fraction; })},
      {"optimizer.ga.population", integer([](C& c) -> int& { return c.optimizer.ga.population; })},
      {"optimizer.ga.bits_per_gene",
       integer([](C& c) -> int& { return c.optimizer.ga.bits_per_gene; })},
      {"optimizer.ga.crossover_rate",
       real([](C& c) -> double& { return c.optimizer.ga.crossover_rate; })},
      {"optimizer.ga.elites", integer([](C& c) -> int& { return c.optimizer.ga.elites; })},
      {"optimizer.ga.initial_mutation_rate",
       real([](C& c) -> double& { return c.optimizer.ga.initial_mutation_rate; })},
      {"optimizer.ga.mutation_factor",
       real([](C& c) -> double& { return c.optimizer.ga.mutation_factor; })},
      {"optimizer.ga.min_mutation_rate",
       real([](C& c) -> double& { return c.optimizer.ga.min_mutation_rate; })},
      {"optimizer.ga.max_mutation_rate",
       real([](C& c) -> double& { return c.optimizer.ga.max_mutation_rate; })},
      {"optimizer.geo.population",
       integer([](C& c) -> int& { return c.optimizer.geo.population; })},
      {"optimizer.geo.attack_propensity_initial",
       real([](C& c) -> double& { return c.optimizer.geo.attack_propensity_initial; })},
      {"optimizer.geo.attack_propensity_final",
       real([](C& c) -> double& { return c.optimizer.geo.attack_propensity_final; })},
      {"optimizer.geo.cruise_propensity_initial",
       real([](C& c) -> double& { return c.optimizer.geo.cruise_propensity_initial; })},
      {"optimizer.geo.cruise_propensity_final",
       real([](C& c) -> double& { return c.optimizer.geo.cruise_propensity_final; })},
      {"alm.enabled", flag([](C& c) -> bool& { return c.alm.enabled; })},
      {"alm.check",
       enumeration<AlmCheck>([](C& c) -> AlmCheck& { return c.alm.check; }, parse_alm_check,
                             [](AlmCheck k) { return to_string(k); })},
      {"alm.max_translation_error_m",
       real([](C& c) -> double& { return c.alm.max_translation_error_m; })},
      {"alm.max_rotation_error_deg",
       real([](C& c) -> double& { return c.alm.max_rotation_error_rad; }, kDeg)},
      {"alm.max_repeats", integer([](C& c) -> int& { return c.alm.max_repeats; })},
      {"alm.lost_after_unverified",
       integer([](C& c) -> int& { return c.alm.lost_after_unverified; })},
      {"alm.min_pair_translation_m",
       real([](C& c) -> double& { return c.alm.min_pair_translation_m; })},
      {"alm.min_pair_rotation_deg",
       real([](C& c) -> double& { return c.alm.min_pair_rotation_rad; }, kDeg)},
      {"alm.hypotheses", integer([](C& c) -> int& { return c.alm.hypotheses; })},
      {"alm.hypothesis_separation_m",
       real([](C& c) -> double& { return c.alm.hypothesis_separation_m; })},
      {"alm.hypothesis_separation_deg",
       real([](C& c) -> double& { return c.alm.hypothesis_separation_rad; }, kDeg)},
      {"alm.hypothesis_fitness_margin_m",
       real([](C& c) -> double& { return c.alm.hypothesis_fitness_margin_m; })},
      {"alm.pair_fitness_gate_m", real([](C& c) -> double& { return c.alm.pair_fitness_gate_m; })},
      {"alm.gate_repeats", integer([](C& c) -> int& { return c.alm.gate_repeats; })},
      {"alm.pool_hypotheses", flag([](C& c) -> bool& { return c.alm.pool_hypotheses; })},
      {"alm.pool_capacity", integer([](C& c) -> int& { return c.alm.pool_capacity; })},
      {"tracking.window_m", real([](C& c) -> double& { return c.tracking.window_m; })},
      {"tracking.window_deg", real([](C& c) -> double& { return c.tracking.window_rad; }, kDeg)},
      {"tracking.continuous", flag([](C& c) -> bool& { return c.tracking.continuous; })},
      {"tracking.lost_after_reanchors",
       integer([](C& c) -> int& { return c.tracking.lost_after_reanchors; })},
      {"tracking.lost_fitness_m", real([](C& c) -> double& { return c.tracking.lost_fitness_m; })},
      {"tracking.max_repeats", integer([](C& c) -> int& { return c.tracking.max_repeats; })},
      {"tracking.prior_weight_m", real([](C& c) -> double& { return c.tracking.prior_weight_m; })},
      {"tracking.prior_sigma_m", real([](C& c) -> double& { return c.tracking.prior_sigma_m; })},
      {"tracking.prior_sigma_deg",
       real([](C& c) -> double& { return c.tracking.prior_sigma_rad; }, kDeg)},
      {"tracking.start_from_initial_pose",
       flag([](C& c) -> bool& { return c.tracking.start_from_initial_pose; })},
      {"refinement.iterations", integer([](C& c) -> int& { return c.refinement.iterations; })},
      {"refinement.initial_step_m",
       real([](C& c) -> double& { return c.refinement.initial_step_m; })},
      {"refinement.initial_step_deg",
       real([](C& c) -> double& { return c.refinement.initial_step_rad; }, kDeg)},
      {"beams.central_beams", integer([](C& c) -> int& { return c.beams.central_beams; })},
      {"beams.max_usable_range_m",
       real([](C& c) -> double& { return c.beams.max_usable_range_m; })},
      {"beams.max_beams_per_laser",
       integer([](C& c) -> int& { return c.beams.max_beams_per_laser; })},
      {"fitness.truncate_m", real([](C& c) -> double& { return c.fitness.truncate_m; })},
      {"fitness.outside_penalty_m",
       real([](C& c) -> double& { return c.fitness.outside_penalty_m; })},
      {"distance.mode",
       enumeration<DistanceMode>([](C& c) -> DistanceMode& { return c.distance.mode; },
                                 parse_distance_mode, [](DistanceMode m) { return to_string(m); })},
      {"distance.point_spacing_m",
       real([](C& c) -> double& { return c.distance.point_spacing_m; })},
      {"distance.field_resolution_m",
       real([](C& c) -> double& { return c.distance.field_resolution_m; })},
      {"distance.field_margin_m", real([](C& c) -> double& { return c.distance.field_margin_m; })},
      {"mcl.min_particles", integer([](C& c) -> int& { return c.mcl.min_particles; })},
      {"mcl.max_particles", integer([](C& c) -> int& { return c.mcl.max_particles; })},
      {"mcl.resample_interval", integer([](C& c) -> int& { return c.mcl.resample_interval; })},
      {"mcl.max_beams", integer([](C& c) -> int& { return c.mcl.max_beams; })},
      {"mcl.kld_err", real([](C& c) -> double& { return c.mcl.kld_err; })},
      {"mcl.kld_z", real([](C& c) -> double& { return c.mcl.kld_z; })},
      {"mcl.bin_size_m", real([](C& c) -> double& { return c.mcl.bin_size_m; })},
      {"mcl.alpha1", real([](C& c) -> double& { return c.mcl.alpha1; })},
      {"mcl.alpha2", real([](C& c) -> double& { return c.mcl.alpha2; })},
      {"mcl.alpha3", real([](C& c) -> double& { return c.mcl.alpha3; })},
      {"mcl.alpha4", real([](C& c) -> double& { return c.mcl.alpha4; })},
      {"mcl.update_min_d_m", real([](C& c) -> double& { return c.mcl.update_min_d_m; })},
      {"mcl.recovery_alpha_slow", real([](C& c) -> double& { return c.mcl.recovery_alpha_slow; })},
      {"mcl.recovery_alpha_fast", real([](C& c) -> double& { return c.mcl.recovery_alpha_fast; })},
      {"mcl.sigma_hit_m", real([](C& c) -> double& { return c.mcl.sigma_hit_m; })},
      {"mcl.z_hit", real([](C& c) -> double& { return c.mcl.z_hit; })},
      {"mcl.z_rand", real([](C& c) -> double& { return c.mcl.z_rand; })},
      {"mcl.likelihood_max_dist_m",
       real([](C& c) -> double& { return c.mcl.likelihood_max_dist_m; })},
      {"mcl.initial_std_m", real([](C& c) -> double& { return c.mcl.initial_std_m; })},
      {"mcl.converged_spread_m", real([](C& c) -> double& { return c.mcl.converged_spread_m; })},
      {"mcl.bin_size_deg", real([](C& c) -> double& { return c.mcl.bin_size_rad; }, kDeg)},
      {"mcl.update_min_a_deg", real([](C& c) -> double& { return c.mcl.update_min_a_rad; }, kDeg)},
      {"mcl.initial_std_deg", real([](C& c) -> double& { return c.mcl.initial_std_rad; }, kDeg)},
      {"mcl.converged_spread_deg",
       real([](C& c) -> double& { return c.mcl.converged_spread_rad; }, kDeg)},
      {"mcl.global_localization", flag([](C& c) -> bool& { return c.mcl.global_localization; })},
      {"global.enabled", flag([](C& c) -> bool& { return c.global.enabled; })},
      {"global.tracker", enumeration<GlobalTracker>(
                             [](C& c) -> GlobalTracker& { return c.global.tracker; },
                             parse_global_tracker, [](GlobalTracker k) { return to_string(k); })},
      {"global.seed_samples", integer([](C& c) -> int& { return c.global.seed_samples; })},
      {"global.seeds", integer([](C& c) -> int& { return c.global.seeds; })},
      {"global.copies_per_seed", integer([](C& c) -> int& { return c.global.copies_per_seed; })},
      {"global.iterations", integer([](C& c) -> int& { return c.global.iterations; })},
      {"global.beams", integer([](C& c) -> int& { return c.global.beams; })},
      {"global.search_every_scans",
       integer([](C& c) -> int& { return c.global.search_every_scans; })},
      {"global.new_hypotheses_per_search",
       integer([](C& c) -> int& { return c.global.new_hypotheses_per_search; })},
      {"global.max_hypotheses", integer([](C& c) -> int& { return c.global.max_hypotheses; })},
      {"global.refine_iterations",
       integer([](C& c) -> int& { return c.global.refine_iterations; })},
      {"global.min_scans", integer([](C& c) -> int& { return c.global.min_scans; })},
      {"global.min_searches", integer([](C& c) -> int& { return c.global.min_searches; })},
      {"global.seed_jitter_m", real([](C& c) -> double& { return c.global.seed_jitter_m; })},
      {"global.max_velocity_m", real([](C& c) -> double& { return c.global.max_velocity_m; })},
      {"global.search_truncate_m",
       real([](C& c) -> double& { return c.global.search_truncate_m; })},
      {"global.separation_m", real([](C& c) -> double& { return c.global.separation_m; })},
      {"global.evidence_floor_m", real([](C& c) -> double& { return c.global.evidence_floor_m; })},
      {"global.evidence_beams", real([](C& c) -> double& { return c.global.evidence_beams; })},
      {"global.evidence_min_scans",
       integer([](C& c) -> int& { return c.global.evidence_min_scans; })},
      {"global.evidence_window_scans",
       integer([](C& c) -> int& { return c.global.evidence_window_scans; })},
      {"global.dominance_nats", real([](C& c) -> double& { return c.global.dominance_nats; })},
      {"global.drop_nats", real([](C& c) -> double& { return c.global.drop_nats; })},
      {"global.background_search_every_scans",
       integer([](C& c) -> int& { return c.global.background_search_every_scans; })},
      {"global.background_seed_samples",
       integer([](C& c) -> int& { return c.global.background_seed_samples; })},
      {"global.min_travel_m", real([](C& c) -> double& { return c.global.min_travel_m; })},
      {"global.max_fix_fitness_m",
       real([](C& c) -> double& { return c.global.max_fix_fitness_m; })},
      {"global.seed_jitter_deg",
       real([](C& c) -> double& { return c.global.seed_jitter_rad; }, kDeg)},
      {"global.separation_deg",
       real([](C& c) -> double& { return c.global.separation_rad; }, kDeg)},
      {"global.min_rotation_deg",
       real([](C& c) -> double& { return c.global.min_rotation_rad; }, kDeg)},
  };
  return table;
}

Status apply_scalar(const Field& field, const YAML::Node& node, LocalizerConfig& config) {
  if (!node.IsScalar()) return make_error("expected a value");
  const std::string text = node.Scalar();
  switch (field.kind) {
    case Field::Kind::kDouble: {
      double value = 0.0;
      if (!YAML::convert<double>::decode(node, value)) {
        return make_error("expected a number, got '" + text + "'");
      }
      field.real(config) = value * field.scale;
      return Status::Ok();
    }
    case Field::Kind::kInt: {
      int value = 0;
      if (!YAML::convert<int>::decode(node, value)) {
        return make_error("expected an integer, got '" + text + "'");
      }
      field.integer(config) = value;
      return Status::Ok();
    }
    case Field::Kind::kBool: {
      bool value = false;
      if (!YAML::convert<bool>::decode(node, value)) {
        return make_error("expected true or false, got '" + text + "'");
      }
      field.flag(config) = value;
      return Status::Ok();
    }
    case Field::Kind::kText:
      return field.parse_text(config, text);
  }
  return make_error("unsupported field");
}

// Where a user finds every key.
constexpr const char* kConfigKeysReference =
    "the fields of core/localize/localizer_config.h, dotted as in to_yaml()";

// "population: unknown key; did you mean pso.population or ga.population?" and
// where every key is listed.
Status unknown_key_error(const std::string& path) {
  std::vector<std::string> keys;
  keys.reserve(fields().size());
  for (const auto& entry : fields()) keys.push_back(entry.first);
  return make_error(path + ": unknown key" + did_you_mean(close_matches(path, keys)) +
                    " (every key: " + std::string(kConfigKeysReference) + ")");
}

Status apply_node(const YAML::Node& node, const std::string& prefix, LocalizerConfig& config) {
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (path == "preset") continue;
    if (entry.second.IsMap()) {
      if (Status s = apply_node(entry.second, path, config); !s.ok()) return s;
      continue;
    }
    const auto it = fields().find(path);
    if (it == fields().end()) return unknown_key_error(path);
    if (Status s = apply_scalar(it->second, entry.second, config); !s.ok()) {
      return make_error(path + ": " + s.error());
    }
  }
  return Status::Ok();
}

}  // namespace

Result<LocalizerConfig> parse_localizer_config(const std::string& yaml_text,
                                               const std::string& source_name,
                                               const LocalizerConfig& base) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return make_error(source_name + ": " + e.what());
  }
  if (root.IsNull()) return base;
  if (!root.IsMap()) return make_error(source_name + ": expected a mapping of keys");
  LocalizerConfig config = base;
  try {
    if (const YAML::Node preset = root["preset"]; preset) {
      const std::string name = preset.as<std::string>();
      if (name == "paper") {
        config = paper_preset();
      } else if (name == "default") {
        config = default_preset();
      } else if (name == "room") {
        config = room_preset();
      } else if (name == "building") {
        config = building_preset();
      } else {
        return make_error(source_name + ": preset: unknown preset '" + name +
                          "' (expected paper, default, room or building)");
      }
    }
    if (Status s = apply_node(root, "", config); !s.ok()) {
      return make_error(source_name + ": " + s.error());
    }
  } catch (const YAML::Exception& e) {
    return make_error(source_name + ": " + e.what());
  }
  if (Status s = validate(config); !s.ok()) return make_error(source_name + ": " + s.error());
  return config;
}

Result<LocalizerConfig> load_localizer_config(const std::filesystem::path& path,
                                              const LocalizerConfig& base) {
  std::ifstream in(path);
  if (!in) return make_error(path.string() + ": cannot open config file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_localizer_config(text.str(), path.string(), base);
}

std::string to_yaml(const LocalizerConfig& config) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  // Group the dotted paths back into nested maps; the table is ordered by path.
  std::vector<std::string> open;                              // current nesting
  LocalizerConfig& c = const_cast<LocalizerConfig&>(config);  // getters are read-only here
  out << YAML::BeginMap;
  for (const auto& [path, field] : fields()) {
    std::vector<std::string> parts;
    std::stringstream split(path);
    for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) {
      ++common;
    }
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    for (size_t i = common; i + 1 < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    out << YAML::Key << parts.back() << YAML::Value;
    switch (field.kind) {
      case Field::Kind::kDouble:
        out << field.real(c) / field.scale;
        break;
      case Field::Kind::kInt:
        out << field.integer(c);
        break;
      case Field::Kind::kBool:
        out << field.flag(c);
        break;
      case Field::Kind::kText:
        out << field.print_text(c);
        break;
    }
  }
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace psoloc
