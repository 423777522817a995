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
    if (key != "type" && key != "unit" && key != "polygons" && key != "segments") {
      return make_error(name + ": unknown key '" + key +
                        "' (expected type, unit, polygons, segments)");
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
