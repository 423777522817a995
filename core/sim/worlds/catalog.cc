#include "core/sim/worlds/worlds.h"

namespace psoloc {

std::vector<World> all_worlds() {
  return {twin_rectangle_world(), twin_alcoves_world(), door_corridor_world(),
          office_world(),         paper_room_world(),   shelf_aisles_world()};
}

std::vector<std::string> world_names() {
  std::vector<std::string> names;
  for (const World& world : all_worlds()) names.push_back(world.name);
  return names;
}

Result<World> world_by_name(std::string_view name) {
  std::string known;
  for (World& world : all_worlds()) {
    if (world.name == name) return std::move(world);
    known += (known.empty() ? "" : ", ") + world.name;
  }
  return make_error("unknown world '" + std::string(name) + "' (expected one of: " + known + ")");
}

}  // namespace psoloc
