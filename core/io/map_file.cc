#include "core/io/map_file.h"

#include <yaml-cpp/yaml.h>

#include "core/io/map_server_map.h"
#include "core/io/wall_map_yaml.h"

namespace psoloc {

Result<Map> load_map(const std::filesystem::path& path) {
  const std::optional<std::string> text = read_file_bytes(path);
  if (!text) return make_error(path.string() + ": cannot open");
  return parse_map(*text, path.string(), path.parent_path(), read_file_bytes);
}

Result<Map> parse_map(const std::string& text, const std::string& name,
                      const std::filesystem::path& base_dir, const MapImageReader& read_image) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return make_error(name + ": invalid YAML: " + e.what());
  }
  if (root.IsMap() && root["image"]) {
    auto grid = parse_map_server_map(text, name, base_dir, read_image);
    if (!grid.ok()) return make_error(grid.error());
    return Map(std::move(grid).value());
  }
  if (root.IsMap() && root["type"]) {
    const YAML::Node type = root["type"];
    if (type.IsScalar() && type.Scalar() == "walls") {
      auto walls = parse_wall_map_yaml(text, name);
      if (!walls.ok()) return make_error(walls.error());
      return Map(std::move(walls).value());
    }
    return make_error(name + ": type: unknown map type '" +
                      (type.IsScalar() ? type.Scalar() : std::string("<not a scalar>")) +
                      "' (expected 'walls')");
  }
  return make_error(name +
                    ": not a map file: expected a top-level 'image:' key (ROS map_server "
                    "grid) or 'type: walls' (wall map)");
}

Status save_map(const std::filesystem::path& path, const Map& map) {
  if (const auto* walls = std::get_if<WallMap>(&map)) return save_wall_map_yaml(path, *walls);
  return save_map_server_map(path, std::get<OccupancyGrid>(map));
}

}  // namespace psoloc
