// PreparedMapCache: one prepared map per (stored map, distance settings), built once
// even by concurrent callers, kept while the map is stored, freed once it is gone.
#include "server/storage/prepared_map_cache.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

using testing::room_map;

std::shared_ptr<const v1::Map> stored(const v1::Map& map) {
  return std::make_shared<const v1::Map>(map);
}

TEST(PreparedMapCache, SharesOnePreparedMapPerMapAndDistanceSettings) {
  PreparedMapCache cache;
  const std::shared_ptr<const v1::Map> map = stored(room_map());
  Result<std::shared_ptr<const PreparedMap>> a = cache.get(map, {});
  Result<std::shared_ptr<const PreparedMap>> b = cache.get(map, {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->get(), b->get());

  DistanceConfig coarse;
  coarse.field_resolution_m = 0.05;
  Result<std::shared_ptr<const PreparedMap>> c = cache.get(map, coarse);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_NE(a->get(), c->get());
  EXPECT_TRUE(same_distance_structure((*c)->distance_config, coarse));

  // A replaced map is another copy: new sessions get a new prepared map.
  Result<std::shared_ptr<const PreparedMap>> d = cache.get(stored(room_map()), {});
  ASSERT_TRUE(d.ok());
  EXPECT_NE(a->get(), d->get());
}

TEST(PreparedMapCache, ConcurrentCallersWaitForOneBuild) {
  PreparedMapCache cache;
  const std::shared_ptr<const v1::Map> map = stored(room_map());
  constexpr int kCallers = 8;
  std::vector<const PreparedMap*> got(kCallers, nullptr);
  std::vector<std::thread> callers;
  for (int i = 0; i < kCallers; ++i) {
    callers.emplace_back([&, i] {
      Result<std::shared_ptr<const PreparedMap>> prepared = cache.get(map, {});
      if (prepared.ok()) got[static_cast<size_t>(i)] = prepared->get();
    });
  }
  for (std::thread& t : callers) t.join();
  // Had two callers built, they would hold different prepared maps.
  for (const PreparedMap* p : got) EXPECT_EQ(p, got[0]);
  EXPECT_NE(got[0], nullptr);
  EXPECT_EQ(cache.live_count(), 1u);
}

TEST(PreparedMapCache, KeepsTheNewestWhileTheMapIsStoredAndFreesItAfter) {
  PreparedMapCache cache;
  std::shared_ptr<const v1::Map> map = stored(room_map());
  DistanceConfig coarse;
  coarse.field_resolution_m = 0.05;
  std::weak_ptr<const PreparedMap> fine;
  std::weak_ptr<const PreparedMap> newest;
  {
    Result<std::shared_ptr<const PreparedMap>> a = cache.get(map, {});
    Result<std::shared_ptr<const PreparedMap>> b = cache.get(map, coarse);
    ASSERT_TRUE(a.ok() && b.ok());
    fine = *a;
    newest = *b;
  }
  // No session holds either: the older settings are freed, the newest stays ready.
  EXPECT_TRUE(fine.expired());
  EXPECT_FALSE(newest.expired());
  Result<std::shared_ptr<const PreparedMap>> again = cache.get(map, coarse);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->get(), newest.lock().get());

  // The map leaves the store while a session still holds its prepared map...
  map.reset();
  cache.purge();
  EXPECT_FALSE(newest.expired());
  // ...and it is freed with that session.
  again = make_error("closed");
  EXPECT_TRUE(newest.expired());
  EXPECT_EQ(cache.live_count(), 0u);
}

TEST(PreparedMapCache, ReportsWhyAMapCannotBePreparedAndKeepsNothing) {
  PreparedMapCache cache;
  const std::shared_ptr<const v1::Map> map = stored(room_map());
  DistanceConfig huge;
  huge.field_resolution_m = 1e-5;  // far more nodes than a field may have
  Result<std::shared_ptr<const PreparedMap>> prepared = cache.get(map, huge);
  ASSERT_FALSE(prepared.ok());
  EXPECT_THAT(prepared.error(), ::testing::StartsWith("map: "));
  EXPECT_EQ(cache.live_count(), 0u);
  EXPECT_TRUE(cache.get(map, {}).ok());
}

}  // namespace
}  // namespace psoloc
