// Fuzzes the ROS map_server reader without touching the disk: the input is the
// YAML text, a NUL byte, then the image file's bytes (PGM or PNG). Promises
// checked: never crash or throw; an accepted grid passes validate(), has the
// image's size and only -1..100 cells.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/map_server_map.h"
#include "core/map/occupancy_grid.h"
#include "tests/fuzz/fuzz_check.h"

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t split = input.find('\0');
  const std::string yaml(input.substr(0, split));
  const std::string_view image_bytes =
      split == std::string_view::npos ? std::string_view() : input.substr(split + 1);

  Result<MapServerMetadata> meta = parse_map_server_yaml(yaml, "fuzz.yaml", "/nonexistent");
  Result<Image8> image = parse_map_image(image_bytes, "fuzz.img");
  if (!meta.ok()) FUZZ_CHECK(!meta.error().empty(), "empty error message");
  if (!image.ok()) {
    FUZZ_CHECK(!image.error().empty(), "empty error message");
    return 0;
  }
  FUZZ_CHECK(image->pixels.size() == static_cast<size_t>(image->width) *
                                         static_cast<size_t>(image->height) *
                                         static_cast<size_t>(image->channels),
             "decoded image has the wrong pixel count");
  // Decoded images go through the default metadata too, so image-only inputs
  // still reach the conversion.
  const MapServerMetadata metadata = meta.ok() ? *meta : MapServerMetadata{};
  Result<OccupancyGrid> grid = occupancy_grid_from_image(*image, metadata);
  if (!grid.ok()) return 0;
  const Status valid = validate(*grid);
  FUZZ_CHECK(valid.ok(), "accepted grid fails validate(): " + valid.error());
  FUZZ_CHECK(grid->width == image->width && grid->height == image->height, "grid size differs");
  for (const int8_t cell : grid->cells) {
    FUZZ_CHECK(cell >= -1 && cell <= 100, "cell value " + std::to_string(cell));
  }
  return 0;
}
