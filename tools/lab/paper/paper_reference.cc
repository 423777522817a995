#include "tools/lab/paper/paper_reference.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace psoloc {

Result<PaperReference> PaperReference::load(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    return make_error(path.string() + ": " + e.what());
  }
  const YAML::Node values = root["values"];
  if (!values || !values.IsMap()) return make_error(name + ": no 'values' map");
  PaperReference reference;
  reference.path_ = path;
  if (root["source"]) reference.source_ = root["source"].as<std::string>("");
  for (const auto& entry : values) {
    const std::string key = entry.first.as<std::string>("");
    const YAML::Node& node = entry.second;
    ReferenceValue v;
    try {
      if (!node.IsMap() || !node["value"]) {
        return make_error(name + ": values." + key + ": no value");
      }
      v.value = node["value"].as<double>();
      if (node["unit"]) v.unit = node["unit"].as<std::string>();
      if (node["ref"]) v.ref = node["ref"].as<std::string>();
    } catch (const YAML::Exception& e) {
      return make_error(name + ": values." + key + ": " + e.what());
    }
    if (!std::isfinite(v.value)) return make_error(name + ": values." + key + ": not finite");
    reference.values_[key] = v;
  }
  return reference;
}

std::optional<ReferenceValue> PaperReference::find(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::filesystem::path default_reference_path() {
#ifdef PSOLOC_SOURCE_DIR
  return std::filesystem::path(PSOLOC_SOURCE_DIR) / "docs" / "results" / "paper_reference.yaml";
#else
  return std::filesystem::path("docs") / "results" / "paper_reference.yaml";
#endif
}

}  // namespace psoloc
