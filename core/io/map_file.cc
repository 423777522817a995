#include "core/io/map_file.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "core/io/map_server_map.h"
#include "core/io/wall_map_yaml.h"

namespace psoloc {

Result<Map> load_map(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(path.string() + ": cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return make_error(path.string() + ": invalid YAML: " + e.what());
  }
  if (root.IsMap() && root["image"]) {
    auto grid = load_map_server_map(path);
    if (!grid.ok()) return make_error(grid.error());
    return Map(std::move(grid).value());
  }
  if (root.IsMap() && root["type"]) {
    const YAML::Node type = root["type"];
    if (type.IsScalar() && type.Scalar() == "walls") {
      auto walls = parse_wall_map_yaml(text, path.string());
      if (!walls.ok()) return make_error(walls.error());
      return Map(std::move(walls).value());
    }
    return make_error(path.string() + ": type: unknown map type '" +
                      (type.IsScalar() ? type.Scalar() : std::string("<not a scalar>")) +
                      "' (expected 'walls')");
  }
  return make_error(path.string() +
                    ": not a map file: expected a top-level 'image:' key (ROS map_server "
                    "grid) or 'type: walls' (wall map)");
}

Status save_map(const std::filesystem::path& path, const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) return save_wall_map_yaml(path, *walls);
  return save_map_server_map(path, std::get<OccupancyGrid>(map));
}

}  // namespace psoloc
