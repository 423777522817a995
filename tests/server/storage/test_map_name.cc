#include "server/storage/map_name.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(MapName, AcceptsTheAllowedAlphabet) {
  for (const std::string& name : std::vector<std::string>{
           "lab", "a", "Lab-2.v1_final", "..x", ".hidden", "x..y", std::string(128, 'a')}) {
    EXPECT_TRUE(validate_map_name(name).ok()) << name;
  }
}

TEST(MapName, RejectsPathsAndOddNames) {
  struct Case {
    std::string name;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", "map name is empty"},
      {".", "map name '.' is reserved"},
      {"..", "map name '..' is reserved"},
      {"../x", "map name '../x' has '/' at position 2; allowed are A-Z a-z 0-9 . _ -"},
      {"/abs", "map name '/abs' has '/' at position 0; allowed are A-Z a-z 0-9 . _ -"},
      {"%2e%2e", "map name '%2e%2e' has '%' at position 0; allowed are A-Z a-z 0-9 . _ -"},
      {"a b", "map name 'a b' has ' ' at position 1; allowed are A-Z a-z 0-9 . _ -"},
      {std::string("a\0b", 3),
       "map name 'a?b' has byte 0x00 at position 1; allowed are A-Z a-z 0-9 . _ -"},
      {"a\\b", "map name 'a\\b' has '\\' at position 1; allowed are A-Z a-z 0-9 . _ -"},
      {std::string(129, 'a'), "map name is 129 characters, must be 1..128"},
  };
  for (const Case& c : cases) {
    Status status = validate_map_name(c.name);
    ASSERT_FALSE(status.ok()) << c.name;
    EXPECT_EQ(status.error(), c.message);
  }
}

}  // namespace
}  // namespace psoloc
