// Fuzzes parse_wall_map_yaml. Promises checked: never crash or throw; an accepted
// map passes validate(); format -> parse reproduces it exactly (the header's
// round-trip guarantee); errors carry a message.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/wall_map_yaml.h"
#include "core/map/wall_map.h"
#include "tests/fuzz/fuzz_check.h"

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  const std::string text(reinterpret_cast<const char*>(data), size);
  Result<WallMap> map = parse_wall_map_yaml(text, "fuzz.yaml");
  if (!map.ok()) {
    FUZZ_CHECK(!map.error().empty(), "empty error message");
    return 0;
  }
  const Status valid = validate(*map);
  FUZZ_CHECK(valid.ok(), "accepted map fails validate(): " + valid.error());

  const std::string formatted = format_wall_map_yaml(*map);
  Result<WallMap> again = parse_wall_map_yaml(formatted, "formatted.yaml");
  FUZZ_CHECK(again.ok(), "formatted map does not parse: " + again.error() + "\n" + formatted);
  FUZZ_CHECK(again->polygons == map->polygons, "polygons differ after round trip\n" + formatted);
  FUZZ_CHECK(again->segments.size() == map->segments.size(), "segment count differs");
  for (size_t i = 0; i < map->segments.size(); ++i) {
    FUZZ_CHECK(
        again->segments[i].a == map->segments[i].a && again->segments[i].b == map->segments[i].b,
        "segment " + std::to_string(i) + " differs after round trip\n" + formatted);
  }
  return 0;
}
