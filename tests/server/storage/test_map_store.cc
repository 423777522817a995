#include "server/storage/map_store.h"

#include <gtest/gtest.h>

#include <fstream>

#include "server/storage/map_file.h"
#include "tests/server/server_test_support.h"

namespace psoloc {
namespace {

namespace fs = std::filesystem;
using testing::grid_map;
using testing::make_temp_dir;
using testing::room_map;

class MapStoreTest : public ::testing::Test {
 protected:
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<MapStore> open() {
    Result<std::unique_ptr<MapStore>> store = MapStore::open(dir_);
    EXPECT_TRUE(store.ok()) << store.error();
    return store.ok() ? std::move(store).value() : nullptr;
  }
  void write_raw(const std::string& file, const std::string& bytes) {
    std::ofstream(dir_ / file, std::ios::binary) << bytes;
  }
  fs::path dir_ = make_temp_dir("mapstore");
};

TEST(MapFile, EncodeDecodeRoundTrip) {
  const v1::Map map = grid_map("g");
  Result<v1::Map> back = decode_map_file(encode_map_file(map));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->SerializeAsString(), map.SerializeAsString());
}

TEST(MapFile, DetectsEveryKindOfDamage) {
  const std::string good = encode_map_file(room_map("r"));
  EXPECT_EQ(decode_map_file(good.substr(0, 10)).error(), "truncated header (10 bytes, need 24)");
  std::string magic = good;
  magic[0] = 'X';
  EXPECT_EQ(decode_map_file(magic).error(), "bad magic");
  std::string version = good;
  version[8] = 9;
  EXPECT_EQ(decode_map_file(version).error(), "unknown format version 9 (this server reads 1)");
  EXPECT_EQ(decode_map_file(good.substr(0, good.size() - 3)).error().find("payload is"), 0U);
  std::string flipped = good;
  flipped.back() = static_cast<char>(flipped.back() ^ 0x40);
  EXPECT_EQ(decode_map_file(flipped).error(), "CRC mismatch");
}

TEST_F(MapStoreTest, PutWritesOneFileAndReloads) {
  {
    auto store = open();
    ASSERT_NE(store, nullptr);
    Result<bool> replaced = store->put(room_map("lab"));
    ASSERT_TRUE(replaced.ok()) << replaced.error();
    EXPECT_FALSE(*replaced);
    ASSERT_TRUE(store->put(grid_map("grid")).ok());
    replaced = store->put(room_map("lab"));
    ASSERT_TRUE(replaced.ok());
    EXPECT_TRUE(*replaced);
  }
  // One file per map, no temp files left behind.
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir_)) files.push_back(entry.path().filename());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"grid.map", "lab.map"}));

  auto reopened = open();
  ASSERT_EQ(reopened->size(), 2U);
  std::shared_ptr<const v1::Map> lab = reopened->get("lab");
  ASSERT_NE(lab, nullptr);
  EXPECT_EQ(lab->SerializeAsString(), room_map("lab").SerializeAsString());
  const std::vector<v1::MapInfo> list = reopened->list();
  ASSERT_EQ(list.size(), 2U);
  EXPECT_EQ(list[0].name(), "grid");
  EXPECT_EQ(list[1].name(), "lab");
}

TEST_F(MapStoreTest, CorruptTruncatedAndUnknownFilesAreSkipped) {
  {
    auto store = open();
    ASSERT_TRUE(store->put(room_map("good")).ok());
  }
  const std::string good = encode_map_file(room_map("other"));
  write_raw("truncated.map", good.substr(0, good.size() / 2));
  std::string corrupt = encode_map_file(room_map("corrupt"));
  corrupt[corrupt.size() - 5] = static_cast<char>(corrupt[corrupt.size() - 5] ^ 1);
  write_raw("corrupt.map", corrupt);
  write_raw("empty.map", "");
  write_raw("renamed.map", encode_map_file(room_map("someone-else")));
  v1::Map invalid = room_map("invalid");
  invalid.mutable_walls()->mutable_polygons(0)->mutable_corners()->DeleteSubrange(1, 3);
  write_raw("invalid.map", encode_map_file(invalid));
  write_raw(".lab.map.1234.tmp", "half a write");
  write_raw("notes.txt", "ignored");

  auto store = open();
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(store->size(), 1U);
  EXPECT_NE(store->get("good"), nullptr);
  std::vector<std::string> skipped = store->skipped_files();
  std::sort(skipped.begin(), skipped.end());
  EXPECT_EQ(skipped, (std::vector<std::string>{"corrupt.map", "empty.map", "invalid.map",
                                               "renamed.map", "truncated.map"}));
  EXPECT_FALSE(fs::exists(dir_ / ".lab.map.1234.tmp"));  // a crashed write's leftover
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt"));
}

TEST_F(MapStoreTest, RemoveDeletesTheFile) {
  auto store = open();
  ASSERT_TRUE(store->put(room_map("lab")).ok());
  Result<bool> removed = store->remove("lab");
  ASSERT_TRUE(removed.ok());
  EXPECT_TRUE(*removed);
  EXPECT_FALSE(fs::exists(dir_ / "lab.map"));
  EXPECT_EQ(store->get("lab"), nullptr);
  removed = store->remove("lab");
  ASSERT_TRUE(removed.ok());
  EXPECT_FALSE(*removed);
  EXPECT_EQ(open()->size(), 0U);
}

TEST_F(MapStoreTest, RefusesBadNamesBeforeTouchingDisk) {
  auto store = open();
  for (const std::string& name :
       std::vector<std::string>{"../x", "/abs", "%2e%2e", std::string(129, 'n'), ".."}) {
    Result<bool> put = store->put(room_map(name));
    EXPECT_FALSE(put.ok()) << name;
  }
  EXPECT_TRUE(fs::is_empty(dir_));
  EXPECT_FALSE(fs::exists(dir_.parent_path() / "x.map"));
}

TEST_F(MapStoreTest, HoldersKeepTheirCopyWhenReplaced) {
  auto store = open();
  ASSERT_TRUE(store->put(room_map("lab")).ok());
  std::shared_ptr<const v1::Map> held = store->get("lab");
  ASSERT_TRUE(store->put(grid_map("lab")).ok());
  EXPECT_TRUE(held->has_walls());
  EXPECT_TRUE(store->get("lab")->has_grid());
}

TEST(MapStoreMemory, EmptyDataDirKeepsMapsInMemory) {
  Result<std::unique_ptr<MapStore>> store = MapStore::open("");
  ASSERT_TRUE(store.ok());
  ASSERT_TRUE((*store)->put(room_map("lab")).ok());
  EXPECT_NE((*store)->get("lab"), nullptr);
}

}  // namespace
}  // namespace psoloc
