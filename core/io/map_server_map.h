#pragma once

// ROS map_server occupancy grids: a YAML file (image, resolution, origin, negate,
// occupied_thresh, free_thresh, mode) next to a PGM or PNG image. Pixel semantics
// follow map_server (ROS 1 image_loader):
//   v = mean of the colour channels (alpha excluded); p = (255 - v) / 255, or v / 255
//   with negate.
//   trinary (default): p > occupied_thresh -> 100, p < free_thresh -> 0, else -1.
//   scale: the same, except in between -> round(99 * (p - free) / (occupied - free)),
//          or -1 when the pixel is fully transparent (alpha 0).
//   raw:   the cell is v itself (after negate), and v > 100 -> -1 (unknown).
// Image row 0 is the top of the map; OccupancyGrid row 0 is the bottom, so rows
// are flipped. The grid's thresholds are occupied_thresh/free_thresh in percent.
// Differences from map_server: trinary mode ignores alpha (ROS 1 averaged it into
// the colour by accident), and a PNG gAMA chunk may be applied by libpng.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/pose2.h"
#include "core/io/image.h"
#include "core/map/occupancy_grid.h"

namespace psoloc {

enum class MapServerMode { kTrinary, kScale, kRaw };

struct MapServerMetadata {
  std::filesystem::path image;  // resolved: relative paths are taken from the YAML's folder
  double resolution_m = 0.05;   // m per pixel
  Pose2 origin;                 // pose of the lower-left pixel's lower-left corner, map frame
  bool negate = false;
  double occupied_thresh = 0.65;  // probability, 0..1
  double free_thresh = 0.196;     // probability, 0..1
  MapServerMode mode = MapServerMode::kTrinary;
  // One line per key map_server does not know (a typo such as `negat: 1` would
  // otherwise be ignored silently); load_map_server_map logs them as warnings.
  std::vector<std::string> warnings;
};

// Parses the YAML text; `name` (the file) prefixes errors, `base_dir` resolves `image`.
// "map.yaml: resolution: expected a number > 0, got '-1'".
Result<MapServerMetadata> parse_map_server_yaml(const std::string& text, const std::string& name,
                                                const std::filesystem::path& base_dir);

// The grid for an image under the given metadata (semantics above).
Result<OccupancyGrid> occupancy_grid_from_image(const Image8& image,
                                                const MapServerMetadata& metadata);

// Decodes a map image from its bytes: PGM (P2/P5) or PNG, told apart by the magic.
// `name` (the image file) names it in errors.
Result<Image8> parse_map_image(std::string_view bytes, const std::string& name);

// The bytes of the image a map_server YAML names (its `image:` resolved against the
// base folder), or nothing when there is no such file.
using MapImageReader =
    std::function<std::optional<std::string>(const std::filesystem::path& image)>;

// The grid of a map_server YAML's text and its image, fetched by `read_image` (from
// disk, or from what a client sent). `name` (the YAML) prefixes errors.
Result<OccupancyGrid> parse_map_server_map(const std::string& text, const std::string& name,
                                           const std::filesystem::path& base_dir,
                                           const MapImageReader& read_image);

// Reads the YAML and its image (PGM P2/P5 or PNG, detected from the file's bytes).
Result<OccupancyGrid> load_map_server_map(const std::filesystem::path& yaml_path);

// Reads a file's bytes; nothing when it cannot be opened.
std::optional<std::string> read_file_bytes(const std::filesystem::path& path);

// Writes yaml_path and an image beside it (same stem, .pgm), as map_saver does:
// P5, free 254, occupied 0, unknown 205, occupied_thresh 0.65, free_thresh 0.196.
Status save_map_server_map(const std::filesystem::path& yaml_path, const OccupancyGrid& grid);

}  // namespace psoloc
