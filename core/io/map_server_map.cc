#include "core/io/map_server_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "core/common/close_matches.h"
#include "core/io/number_format.h"
#include "core/io/pgm_image.h"
#include "core/io/png_image.h"

namespace psoloc {
namespace {

std::string scalar_text(const YAML::Node& node) {
  return node.IsScalar() ? node.Scalar() : std::string("<not a scalar>");
}

Result<double> get_number(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) return make_error(where + ": expected a number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v))
      return make_error(where + ": expected a finite number, got '" + node.Scalar() + "'");
    return v;
  } catch (const YAML::Exception&) {
    return make_error(where + ": expected a number, got '" + node.Scalar() + "'");
  }
}

}  // namespace

Result<MapServerMetadata> parse_map_server_yaml(const std::string& text, const std::string& name,
                                                const std::filesystem::path& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return make_error(name + ": invalid YAML: " + e.what());
  }
  if (!root.IsMap()) return make_error(name + ": expected a YAML mapping with an 'image' key");
  MapServerMetadata meta;
  // Warned, not refused as the wall-map reader does: map_server itself ignores
  // extra keys, so a YAML that works there must load here too.
  const std::vector<std::string> known = {"image",       "resolution",      "origin", "negate",
                                          "free_thresh", "occupied_thresh", "mode"};
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    meta.warnings.push_back(name + ": " + key +
                            ": unknown map_server key, ignored (known: image, resolution, origin, "
                            "negate, occupied_thresh, free_thresh, mode)" +
                            did_you_mean(close_matches(key, known)));
  }

  const YAML::Node image = root["image"];
  if (!image || !image.IsScalar() || image.Scalar().empty()) {
    return make_error(name + ": image: missing (the image file's path)");
  }
  const std::filesystem::path image_path = image.Scalar();
  meta.image = image_path.is_absolute() ? image_path : base_dir / image_path;

  if (!root["resolution"]) return make_error(name + ": resolution: missing (m per pixel)");
  auto resolution = get_number(root["resolution"], name + ": resolution");
  if (!resolution.ok()) return make_error(resolution.error());
  if (*resolution <= 0.0) {
    return make_error(name + ": resolution: expected a number > 0, got '" +
                      scalar_text(root["resolution"]) + "'");
  }
  meta.resolution_m = *resolution;

  const YAML::Node origin = root["origin"];
  if (!origin) return make_error(name + ": origin: missing ([x, y, yaw])");
  if (!origin.IsSequence() || origin.size() != 3) {
    return make_error(name + ": origin: expected [x, y, yaw]");
  }
  double o[3];
  for (size_t i = 0; i < 3; ++i) {
    auto v = get_number(origin[i], name + ": origin[" + std::to_string(i) + "]");
    if (!v.ok()) return make_error(v.error());
    o[i] = *v;
  }
  // Keep yaw as written (not wrapped) so a save/load round trip is exact.
  meta.origin.x = o[0];
  meta.origin.y = o[1];
  meta.origin.theta = o[2];

  if (const YAML::Node negate = root["negate"]) {
    // map_server reads an int; accept true/false too.
    const std::string v = scalar_text(negate);
    if (v == "0" || v == "false" || v == "False") {
      meta.negate = false;
    } else if (v == "1" || v == "true" || v == "True") {
      meta.negate = true;
    } else {
      return make_error(name + ": negate: expected 0 or 1, got '" + v + "'");
    }
  }
  for (const auto& [key, target] :
       {std::pair<const char*, double*>{"occupied_thresh", &meta.occupied_thresh},
        std::pair<const char*, double*>{"free_thresh", &meta.free_thresh}}) {
    if (!root[key]) continue;  // map_server requires them; the defaults are map_saver's
    auto v = get_number(root[key], name + ": " + key);
    if (!v.ok()) return make_error(v.error());
    if (*v < 0.0 || *v > 1.0) {
      return make_error(name + ": " + key + ": expected a probability in [0, 1], got '" +
                        scalar_text(root[key]) + "'");
    }
    *target = *v;
  }
  if (meta.free_thresh >= meta.occupied_thresh) {
    return make_error(name + ": free_thresh: must be below occupied_thresh");
  }
  if (const YAML::Node mode = root["mode"]) {
    const std::string v = scalar_text(mode);
    if (v == "trinary") {
      meta.mode = MapServerMode::kTrinary;
    } else if (v == "scale") {
      meta.mode = MapServerMode::kScale;
    } else if (v == "raw") {
      meta.mode = MapServerMode::kRaw;
    } else {
      return make_error(name + ": mode: expected trinary, scale or raw, got '" + v + "'");
    }
  }
  return meta;
}

Result<OccupancyGrid> occupancy_grid_from_image(const Image8& image,
                                                const MapServerMetadata& meta) {
  if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4) {
    return make_error("image: empty or unsupported image");
  }
  OccupancyGrid grid;
  grid.width = image.width;
  grid.height = image.height;
  grid.resolution_m = meta.resolution_m;
  grid.origin = meta.origin;
  grid.occupied_threshold = static_cast<int>(std::lround(meta.occupied_thresh * 100.0));
  grid.free_threshold = static_cast<int>(std::lround(meta.free_thresh * 100.0));
  if (grid.free_threshold >= grid.occupied_threshold) {
    grid.free_threshold = std::max(0, grid.occupied_threshold - 1);
  }
  grid.cells.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height));
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  const int color_channels = has_alpha ? image.channels - 1 : image.channels;
  for (int row = 0; row < image.height; ++row) {
    const int grid_row = image.height - 1 - row;  // image row 0 is the top
    for (int col = 0; col < image.width; ++col) {
      const uint8_t* px = image.pixel(col, row);
      int sum = 0;
      for (int c = 0; c < color_channels; ++c) sum += px[c];
      double v = static_cast<double>(sum) / color_channels;
      const int alpha = has_alpha ? px[image.channels - 1] : 255;
      if (meta.negate) v = 255.0 - v;
      int8_t cell = OccupancyGrid::kUnknown;
      if (meta.mode == MapServerMode::kRaw) {
        const long raw = std::lround(v);
        cell = raw <= 100 ? static_cast<int8_t>(raw) : OccupancyGrid::kUnknown;
      } else {
        const double p = (255.0 - v) / 255.0;
        if (p > meta.occupied_thresh) {
          cell = OccupancyGrid::kOccupied;
        } else if (p < meta.free_thresh) {
          cell = OccupancyGrid::kFree;
        } else if (meta.mode == MapServerMode::kTrinary || alpha == 0) {
          cell = OccupancyGrid::kUnknown;
        } else {
          const double ratio = (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
          cell = static_cast<int8_t>(std::lround(99.0 * ratio));
        }
      }
      grid.cells[static_cast<size_t>(grid_row) * static_cast<size_t>(grid.width) +
                 static_cast<size_t>(col)] = cell;
    }
  }
  return grid;
}

Result<Image8> parse_map_image(std::string_view bytes, const std::string& name) {
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5')) {
    return parse_pgm(bytes, name);
  }
  if (bytes.size() >= 4 && static_cast<unsigned char>(bytes[0]) == 0x89 && bytes[1] == 'P' &&
      bytes[2] == 'N' && bytes[3] == 'G') {
    return parse_png(bytes, name);
  }
  return make_error("'" + name + "' is not a PGM (P2/P5) or PNG image");
}

std::optional<std::string> read_file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

Result<OccupancyGrid> parse_map_server_map(const std::string& text, const std::string& name,
                                           const std::filesystem::path& base_dir,
                                           const MapImageReader& read_image) {
  auto meta = parse_map_server_yaml(text, name, base_dir);
  if (!meta.ok()) return make_error(meta.error());
  for (const std::string& warning : meta->warnings) spdlog::warn("{}", warning);

  const std::string where = name + ": image: ";
  const std::optional<std::string> bytes = read_image(meta->image);
  if (!bytes) return make_error(where + "cannot open '" + meta->image.string() + "'");
  Result<Image8> image = parse_map_image(*bytes, meta->image.string());
  if (!image.ok()) return make_error(where + image.error());
  auto grid = occupancy_grid_from_image(*image, *meta);
  if (!grid.ok()) return make_error(where + grid.error());
  return grid;
}

Result<OccupancyGrid> load_map_server_map(const std::filesystem::path& yaml_path) {
  const std::optional<std::string> text = read_file_bytes(yaml_path);
  if (!text) return make_error(yaml_path.string() + ": cannot open");
  return parse_map_server_map(*text, yaml_path.string(), yaml_path.parent_path(), read_file_bytes);
}

Status save_map_server_map(const std::filesystem::path& yaml_path, const OccupancyGrid& grid) {
  if (Status status = validate(grid); !status.ok()) {
    return make_error(yaml_path.string() + ": " + status.error());
  }
  std::filesystem::path image_path = yaml_path;
  image_path.replace_extension(".pgm");
  std::vector<uint8_t> gray(grid.cells.size());
  for (int row = 0; row < grid.height; ++row) {
    const int image_row = grid.height - 1 - row;
    for (int col = 0; col < grid.width; ++col) {
      uint8_t v = 205;  // unknown
      if (grid.is_occupied(col, row)) {
        v = 0;
      } else if (grid.is_free(col, row)) {
        v = 254;
      }
      gray[static_cast<size_t>(image_row) * static_cast<size_t>(grid.width) +
           static_cast<size_t>(col)] = v;
    }
  }
  if (Status status = write_pgm(image_path, grid.width, grid.height, gray); !status.ok()) {
    return status;
  }
  std::ofstream out(yaml_path);
  if (!out) return make_error(yaml_path.string() + ": cannot open for writing");
  out << "image: " << image_path.filename().string() << "\n"
      << "mode: trinary\n"
      << "resolution: " << format_double(grid.resolution_m) << "\n"
      << "origin: [" << format_double(grid.origin.x) << ", " << format_double(grid.origin.y) << ", "
      << format_double(grid.origin.theta) << "]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n";
  if (!out) return make_error(yaml_path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace psoloc
