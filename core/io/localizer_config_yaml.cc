#include "core/io/localizer_config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "core/common/parse_number.h"
#include "core/config/config_presets.h"
#include "core/config/config_schema.h"
#include "core/config/config_validation.h"

namespace psoloc {

namespace {

// One YAML scalar as a display value of the row's type.
Result<ConfigValue> read_scalar(const ConfigRow& row, const YAML::Node& node) {
  if (!node.IsScalar()) return make_error("expected a value");
  const std::string& text = node.Scalar();
  switch (row.type) {
    case ConfigType::kNumber: {
      double value = 0.0;
      if (!YAML::convert<double>::decode(node, value)) {
        return make_error("expected a number, got '" + text + "'");
      }
      return ConfigValue{value};
    }
    case ConfigType::kInteger: {
      if (row.unsigned64) {
        Result<uint64_t> value = parse_unsigned(text, "value");
        if (!value.ok()) return make_error(value.error());
        return ConfigValue{*value};
      }
      int64_t value = 0;
      if (!YAML::convert<int64_t>::decode(node, value)) {
        return make_error("expected an integer, got '" + text + "'");
      }
      return ConfigValue{value};
    }
    case ConfigType::kFlag: {
      bool value = false;
      if (!YAML::convert<bool>::decode(node, value)) {
        return make_error("expected true or false, got '" + text + "'");
      }
      return ConfigValue{value};
    }
    case ConfigType::kChoice:
      return ConfigValue{text};
  }
  return make_error("unsupported type");
}

// "population: unknown key; did you mean optimizer.pso.population or ...?"
Status unknown_key_error(const std::string& path) {
  return make_error(path + ": unknown key" + config_key_suggestions(path) + " (" +
                    std::string(kConfigKeysHint) + ")");
}

Status apply_node(const YAML::Node& node, const std::string& prefix, LocalizerConfig& config) {
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    std::string path = prefix;
    if (!path.empty()) path += '.';
    path += key;
    if (path == "preset") continue;
    if (entry.second.IsMap()) {
      if (Status s = apply_node(entry.second, path, config); !s.ok()) return s;
      continue;
    }
    const ConfigRow* row = find_config_row(path);
    if (row == nullptr) return unknown_key_error(path);
    Result<ConfigValue> value = read_scalar(*row, entry.second);
    if (!value.ok()) return make_error(path + ": " + value.error());
    // The row's own error already names the key.
    if (Status s = row->set(config, from_display(*row, *value)); !s.ok()) return s;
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
      Result<LocalizerConfig> named = preset_config(preset.as<std::string>());
      if (!named.ok()) return make_error(source_name + ": preset: " + named.error());
      config = *named;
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
  // A node tree keeps the rows' order; each leaf is the row's display text.
  YAML::Node root(YAML::NodeType::Map);
  for (const ConfigRow& row : config_schema()) {
    std::vector<std::string> parts;
    std::stringstream split(row.key);
    for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
    YAML::Node node = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = node[parts[i]];
      node.reset(child);
    }
    node[parts.back()] = format_value(to_display(row, row.get(config)));
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace psoloc
