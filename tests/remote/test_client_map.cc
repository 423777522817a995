// Core maps <-> the SDK's map types (remote/client_map.h): a wall map keeps its
// free space both ways, so `psoloc map get --out` writes back what was put.

#include "remote/client_map.h"

#include <gtest/gtest.h>

#include "tests/support/wall_map_fixture.h"

namespace psoloc {
namespace {

TEST(ClientMap, WallMapFreeSpaceRoundTrips) {
  WallMap walls = testing::wall_with_free_space(0.25);
  const OccupancyGrid free = *walls.free_space;
  const client::Map sdk = to_client(Map(walls), "lab");
  const auto& w = std::get<client::WallMap>(sdk.content);
  ASSERT_TRUE(w.free_space.has_value());
  EXPECT_EQ(w.free_space->width, 3U);
  EXPECT_EQ(w.free_space->cells, free.cells);
  Result<Map> back = from_client(sdk);
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& core = std::get<WallMap>(*back);
  ASSERT_TRUE(core.free_space.has_value());
  EXPECT_EQ(core.free_space->cells, free.cells);
  EXPECT_EQ(core.free_space->origin.theta, 0.25);
  EXPECT_EQ(core.free_space->resolution_m, 0.1);
  // A wall map without one stays without one; a free space with no free cell is refused.
  walls.free_space.reset();
  Result<Map> plain = from_client(to_client(Map(walls), "lab"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_FALSE(std::get<WallMap>(*plain).free_space.has_value());
  client::Map none_free = sdk;
  std::get<client::WallMap>(none_free.content).free_space->cells.assign(6, -1);
  Result<Map> refused = from_client(none_free);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("free_space: no free cell"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace psoloc
