#include "wire/config_convert.h"

#include <set>
#include <string>

#include "core/config/config_presets.h"
#include "core/config/config_schema.h"
#include "core/config/config_validation.h"
#include "core/io/localizer_config_yaml.h"

namespace psoloc {

namespace {

void set_value(const ConfigValue& value, v1::ConfigOverride& out) {
  if (const double* d = std::get_if<double>(&value)) {
    out.set_number(*d);
  } else if (const int64_t* i = std::get_if<int64_t>(&value)) {
    out.set_integer(*i);
  } else if (const bool* b = std::get_if<bool>(&value)) {
    out.set_flag(*b);
  } else if (const std::string* s = std::get_if<std::string>(&value)) {
    out.set_choice(*s);
  }
}

Result<ConfigValue> get_value(const v1::ConfigOverride& in) {
  switch (in.value_case()) {
    case v1::ConfigOverride::kNumber:
      return ConfigValue{in.number()};
    case v1::ConfigOverride::kInteger:
      return ConfigValue{in.integer()};
    case v1::ConfigOverride::kFlag:
      return ConfigValue{in.flag()};
    case v1::ConfigOverride::kChoice:
      return ConfigValue{in.choice()};
    case v1::ConfigOverride::VALUE_NOT_SET:
      break;
  }
  return make_error("no value (set number, integer, flag or choice)");
}

}  // namespace

v1::SessionConfig to_proto(const LocalizerConfig& config) {
  const PresetOverrides overrides = closest_preset_overrides(config);
  v1::SessionConfig p;
  p.set_preset(overrides.preset);
  for (const auto& [row, value] : overrides.values) {
    if (const uint64_t* seed = std::get_if<uint64_t>(&value)) {  // the typed field
      p.set_seed(*seed);
      continue;
    }
    v1::ConfigOverride* out = p.add_overrides();
    out->set_key(row->key);
    set_value(value, *out);
  }
  return p;
}

Result<LocalizerConfig> from_proto(const v1::SessionConfig& p) {
  Result<LocalizerConfig> preset = preset_config(p.preset());
  if (!preset.ok()) return make_error("config.preset: " + preset.error());
  LocalizerConfig c = *preset;
  if (!p.yaml().empty()) {
    // The CLI's --config file, read by the same reader over the same preset.
    const std::string name = p.yaml_name().empty() ? "config.yaml" : p.yaml_name();
    Result<LocalizerConfig> parsed = parse_localizer_config(p.yaml(), name, c);
    if (!parsed.ok()) return make_error("config.yaml: " + parsed.error());
    c = *parsed;
  }
  if (!p.optimizer().empty()) {
    if (Status s = find_config_row("optimizer.kind")->set(c, ConfigValue{p.optimizer()}); !s.ok()) {
      return make_error("config.optimizer: " + s.error());
    }
  }
  if (p.has_seed()) c.seed = p.seed();
  if (p.has_initial_pose()) {
    c.initial_pose = Pose2{p.initial_pose().x(), p.initial_pose().y(), p.initial_pose().theta()};
  }
  std::set<std::string> seen;
  for (int i = 0; i < p.overrides_size(); ++i) {
    const v1::ConfigOverride& o = p.overrides(i);
    const std::string where = "config.overrides[" + std::to_string(i) + "]";
    const ConfigRow* row = find_config_row(o.key());
    if (row == nullptr) {
      return make_error(where + ": unknown key '" + o.key() + "'" +
                        config_key_suggestions(o.key()) + " (" + std::string(kConfigKeysHint) +
                        ")");
    }
    if (!row->travels) return make_error(where + ": " + o.key() + " is not settable on a server");
    if (!seen.insert(o.key()).second) return make_error(where + ": " + o.key() + " is set twice");
    Result<ConfigValue> value = get_value(o);
    if (!value.ok()) return make_error(where + " (" + o.key() + "): " + value.error());
    if (Status s = row->set(c, from_display(*row, *value)); !s.ok()) {
      return make_error(where + ": " + s.error());
    }
  }
  if (Status s = validate(c); !s.ok()) return make_error("config: " + s.error());
  return c;
}

}  // namespace psoloc
