#include "core/sim/bundled_workspace.h"
#include "core/sim/worlds/worlds.h"

namespace psoloc {

// The bundled reconstruction of the paper's lab along its path M1..M7. Through
// Pepper's narrow lasers much of it is flat rectangle wall, and its half turn
// about the room's centre is the look-alike the paper's trap pose P1 falls into
// (bundled_trap_twin_pose); the inset, notch and chamfer break it.
World paper_room_world() {
  World world;
  world.name = "paper_room";
  world.summary = "the paper's 4 x 3.2 m room along M1..M7 (near half-turn look-alikes)";
  world.map = bundled_workspace();
  world.waypoints = bundled_m_poses();
  world.twins = {{4.0, 3.2, kPi}};
  return world;
}

}  // namespace psoloc
