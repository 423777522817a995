#pragma once

// The simulator's worlds with repeated structure (issue 10): where a localizer
// must say "ambiguous" until the data can tell the places apart. Each world is
// one definition in its own file here; the catalog below names them for
// `psoloc simulate --world`, the tests and the integrity bench.

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/sim/world.h"

namespace psoloc {

// A 6 x 4 m rectangle, nothing else: every pose has a half-turn twin that sees
// exactly the same, forever.
World twin_rectangle_world();
// A 14 x 5 m room with two identical alcoves 3.2 m apart in one long wall; the
// robot starts facing the first one.
World twin_alcoves_world();
// A 30 m corridor with identical recessed doors every 3 m on both sides and one
// chamfered corner at its east end; the robot starts in the middle.
World door_corridor_world();
// An 18 x 9 m office: four identical rooms off a corridor, and an open-plan lab
// with a pillar, a cabinet and a chamfered corner; the robot starts inside a room.
World office_world();
// The paper's 4 x 3.2 m room (core/sim/bundled_workspace.h) along M1..M7.
World paper_room_world();
// A 14 x 10 m warehouse: four identical shelf rows at a 2.8 m pitch, a charging
// dock and a door; the robot starts in the middle of the centre aisle.
World shelf_aisles_world();

// Every world above, in this order.
std::vector<World> all_worlds();
// Their names, in the same order.
std::vector<std::string> world_names();
// The world called `name`; the error lists the names there are.
Result<World> world_by_name(std::string_view name);

}  // namespace psoloc
