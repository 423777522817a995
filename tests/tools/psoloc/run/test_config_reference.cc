#include "tools/psoloc/run/config_reference.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config/config_schema.h"
#include "tests/support/source_dir.h"

namespace psoloc {
namespace {

TEST(ConfigReference, EveryKeyIsListed) {
  const std::string text = config_reference_text();
  const std::string markdown = config_reference_markdown();
  for (const ConfigRow& row : config_schema()) {
    EXPECT_THAT(text, ::testing::HasSubstr(row.key + "  ")) << row.key;
    EXPECT_THAT(markdown, ::testing::HasSubstr("| `" + row.key + "` |")) << row.key;
  }
  // Degrees in the reference where the YAML uses them.
  EXPECT_THAT(text, ::testing::HasSubstr(
                        "alm.max_rotation_error_deg  number  deg  (0, inf)  15 / 15 / 15"));
}

// docs/config.md is `psoloc config schema --markdown`: regenerate it with
//   build/bin/psoloc config schema --markdown > docs/config.md
TEST(ConfigReference, DocsConfigMdIsNotStale) {
  const std::filesystem::path doc = testing::source_dir() / "docs" / "config.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc << " is missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), config_reference_markdown())
      << doc << " is stale: psoloc config schema --markdown > docs/config.md";
}

}  // namespace
}  // namespace psoloc
