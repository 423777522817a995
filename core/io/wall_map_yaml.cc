#include "core/io/wall_map_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/number_format.h"

namespace psoloc {
namespace {

Result<Eigen::Vector2d> parse_point(const YAML::Node& node, const std::string& where,
                                    double scale) {
  if (!node.IsSequence() || node.size() != 2 || !node[0].IsScalar() || !node[1].IsScalar()) {
    return make_error(where + ": expected [x, y]");
  }
  double xy[2];
  for (size_t i = 0; i < 2; ++i) {
    const char* axis = i == 0 ? ".x" : ".y";
    try {
      xy[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      return make_error(where + axis + ": expected a number, got '" + node[i].Scalar() + "'");
    }
    if (!std::isfinite(xy[i])) {
      return make_error(where + axis + ": expected a finite number, got '" + node[i].Scalar() +
                        "'");
    }
  }
  return Eigen::Vector2d(xy[0] * scale, xy[1] * scale);
}

Result<double> parse_number(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) return make_error(where + ": expected a number");
  try {
    const double v = node.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  return make_error(where + ": expected a finite number, got '" + node.Scalar() + "'");
}

Result<long long> parse_count(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) return make_error(where + ": expected a whole number >= 0");
  try {
    const long long v = node.as<long long>();
    if (v >= 0) return v;
  } catch (const YAML::Exception&) {
  }
  return make_error(where + ": expected a whole number >= 0, got '" + node.Scalar() + "'");
}

// free_space: {resolution, origin: [x, y, yaw], size: [width, height], runs: [...]}:
// run lengths over the cells, row-major from the bottom row, alternating not-free
// and free, starting with not-free (a leading 0 when the first cell is free).
Result<OccupancyGrid> parse_free_space(const YAML::Node& node, const std::string& where,
                                       double scale) {
  if (!node.IsMap()) {
    return make_error(where + ": expected a mapping with resolution, origin, size, runs");
  }
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (key != "resolution" && key != "origin" && key != "size" && key != "runs") {
      return make_error(where + ": unknown key '" + key +
                        "' (expected resolution, origin, size, runs)");
    }
  }
  OccupancyGrid grid;
  Result<double> resolution = parse_number(node["resolution"], where + ".resolution");
  if (!resolution.ok()) return make_error(resolution.error());
  if (!(*resolution > 0.0)) return make_error(where + ".resolution: must be > 0");
  grid.resolution_m = *resolution * scale;
  const YAML::Node origin = node["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) {
    return make_error(where + ".origin: expected [x, y, yaw]");
  }
  double o[3];
  for (size_t i = 0; i < 3; ++i) {
    Result<double> v = parse_number(origin[i], where + ".origin[" + std::to_string(i) + "]");
    if (!v.ok()) return make_error(v.error());
    o[i] = *v;
  }
  grid.origin = Pose2(o[0] * scale, o[1] * scale, o[2]);
  const YAML::Node size = node["size"];
  if (!size || !size.IsSequence() || size.size() != 2) {
    return make_error(where + ".size: expected [width, height] in cells");
  }
  Result<long long> width = parse_count(size[0], where + ".size[0]");
  if (!width.ok()) return make_error(width.error());
  Result<long long> height = parse_count(size[1], where + ".size[1]");
  if (!height.ok()) return make_error(height.error());
  constexpr long long kMaxCells = 1LL << 31;
  if (*width < 1 || *height < 1 || *width > kMaxCells / *height) {
    return make_error(where + ".size: width and height must be >= 1 with at most 2^31 cells");
  }
  grid.width = static_cast<int>(*width);
  grid.height = static_cast<int>(*height);
  const auto cells = static_cast<size_t>(*width * *height);
  grid.cells.reserve(cells);
  const YAML::Node runs = node["runs"];
  if (!runs || !runs.IsSequence()) return make_error(where + ".runs: expected a list of counts");
  for (size_t i = 0; i < runs.size(); ++i) {
    Result<long long> run = parse_count(runs[i], where + ".runs[" + std::to_string(i) + "]");
    if (!run.ok()) return make_error(run.error());
    if (static_cast<unsigned long long>(*run) > cells - grid.cells.size()) {
      return make_error(where + ".runs[" + std::to_string(i) + "]: the runs cover more than " +
                        std::to_string(cells) + " cells (width x height)");
    }
    const int8_t value = i % 2 == 0 ? OccupancyGrid::kUnknown : OccupancyGrid::kFree;
    grid.cells.insert(grid.cells.end(), static_cast<size_t>(*run), value);
  }
  if (grid.cells.size() != cells) {
    return make_error(where + ".runs: cover " + std::to_string(grid.cells.size()) +
                      " cells, expected width x height = " + std::to_string(cells));
  }
  return grid;
}

void append_free_space(std::string& out, const OccupancyGrid& grid) {
  out.append("free_space:\n  resolution: ").append(format_double(grid.resolution_m));
  out.append("\n  origin: [").append(format_double(grid.origin.x)).append(", ");
  out.append(format_double(grid.origin.y)).append(", ").append(format_double(grid.origin.theta));
  out.append("]\n  size: [").append(std::to_string(grid.width)).append(", ");
  out.append(std::to_string(grid.height)).append("]\n  runs: [");
  bool free = false;
  size_t run = 0;
  size_t written = 0;
  const auto flush = [&] {
    if (written > 0) out.append(written % 20 == 0 ? ",\n    " : ", ");
    out.append(std::to_string(run));
    ++written;
  };
  for (int row = 0; row < grid.height; ++row) {
    for (int col = 0; col < grid.width; ++col) {
      if (grid.is_free(col, row) != free) {
        flush();
        free = !free;
        run = 0;
      }
      ++run;
    }
  }
  flush();
  out.append("]\n");
}

}  // namespace

Result<WallMap> parse_wall_map_yaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return make_error(name + ": invalid YAML: " + e.what());
  }
  if (!root.IsMap()) return make_error(name + ": expected a YAML mapping with 'type: walls'");
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (key != "type" && key != "unit" && key != "polygons" && key != "segments" &&
        key != "free_space") {
      return make_error(name + ": unknown key '" + key +
                        "' (expected type, unit, polygons, segments, free_space)");
    }
  }
  const YAML::Node type = root["type"];
  if (!type) return make_error(name + ": type: missing (expected 'type: walls')");
  if (!type.IsScalar() || type.Scalar() != "walls") {
    return make_error(name + ": type: expected 'walls', got '" +
                      (type.IsScalar() ? type.Scalar() : std::string("<not a scalar>")) + "'");
  }
  double scale = 1.0;
  if (const YAML::Node unit = root["unit"]) {
    const std::string u = unit.IsScalar() ? unit.Scalar() : "<not a scalar>";
    if (u == "m") {
      scale = 1.0;
    } else if (u == "cm") {
      scale = 0.01;
    } else if (u == "mm") {
      scale = 0.001;
    } else {
      return make_error(name + ": unit: expected m, cm or mm, got '" + u + "'");
    }
  }
  WallMap map;
  if (const YAML::Node polygons = root["polygons"]; polygons && !polygons.IsNull()) {
    if (!polygons.IsSequence()) return make_error(name + ": polygons: expected a list");
    for (size_t i = 0; i < polygons.size(); ++i) {
      const std::string where = name + ": polygons[" + std::to_string(i) + "]";
      const YAML::Node polygon = polygons[i];
      if (!polygon.IsSequence()) return make_error(where + ": expected a list of [x, y] corners");
      Polygon corners;
      for (size_t k = 0; k < polygon.size(); ++k) {
        auto p = parse_point(polygon[k], where + "[" + std::to_string(k) + "]", scale);
        if (!p.ok()) return make_error(p.error());
        corners.push_back(*p);
      }
      map.polygons.push_back(std::move(corners));
    }
  }
  if (const YAML::Node segments = root["segments"]; segments && !segments.IsNull()) {
    if (!segments.IsSequence()) return make_error(name + ": segments: expected a list");
    for (size_t i = 0; i < segments.size(); ++i) {
      const std::string where = name + ": segments[" + std::to_string(i) + "]";
      const YAML::Node segment = segments[i];
      if (!segment.IsSequence() || segment.size() != 2) {
        return make_error(where + ": expected [[x1, y1], [x2, y2]]");
      }
      auto a = parse_point(segment[0], where + "[0]", scale);
      if (!a.ok()) return make_error(a.error());
      auto b = parse_point(segment[1], where + "[1]", scale);
      if (!b.ok()) return make_error(b.error());
      map.segments.push_back({*a, *b});
    }
  }
  if (const YAML::Node free_space = root["free_space"]; free_space && !free_space.IsNull()) {
    Result<OccupancyGrid> grid = parse_free_space(free_space, name + ": free_space", scale);
    if (!grid.ok()) return make_error(grid.error());
    map.free_space = std::move(grid).value();
  }
  if (Status status = validate(map); !status.ok()) return make_error(name + ": " + status.error());
  return map;
}

Result<WallMap> load_wall_map_yaml(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return make_error(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_wall_map_yaml(text.str(), path.string());
}

std::string format_wall_map_yaml(const WallMap& map) {
  // Appends piecewise: GCC 12 -Wrestrict misfires on chained std::string operator+.
  const auto point = [](std::string& out, const Eigen::Vector2d& p) {
    out.append("[").append(format_double(p.x())).append(", ").append(format_double(p.y()));
    out.append("]");
  };
  std::string out = "type: walls\nunit: m\n";
  out += map.polygons.empty() ? "polygons: []\n" : "polygons:\n";
  for (const Polygon& polygon : map.polygons) {
    out += "  - [";
    for (size_t k = 0; k < polygon.size(); ++k) {
      if (k > 0) out.append(", ");
      point(out, polygon[k]);
    }
    out += "]\n";
  }
  out += map.segments.empty() ? "segments: []\n" : "segments:\n";
  for (const Segment& s : map.segments) {
    out.append("  - [");
    point(out, s.a);
    out.append(", ");
    point(out, s.b);
    out.append("]\n");
  }
  if (map.free_space) append_free_space(out, *map.free_space);
  return out;
}

Status save_wall_map_yaml(const std::filesystem::path& path, const WallMap& map) {
  if (Status status = validate(map); !status.ok()) {
    return make_error(path.string() + ": " + status.error());
  }
  std::ofstream out(path);
  if (!out) return make_error(path.string() + ": cannot open for writing");
  out << format_wall_map_yaml(map);
  if (!out) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace psoloc
