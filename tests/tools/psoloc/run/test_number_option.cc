// Whole-number flags refuse what CLI11 alone would wrap or truncate: `--seed -3`
// was 18446744073709551613.

#include "tools/psoloc/run/number_option.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace psoloc {
namespace {

// Parses `--seed VALUE` on a fresh app; returns the error text, "" on success.
std::string parse_seed(const std::string& value, uint64_t* seed) {
  CLI::App app;
  app.add_option("--seed", *seed)->check(whole_number_of<uint64_t>());
  std::vector<std::string> args = {value, "--seed"};  // CLI11 takes them reversed
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(NumberOption, AcceptsTheWholeRange) {
  uint64_t seed = 7;
  EXPECT_EQ(parse_seed("0", &seed), "");
  EXPECT_EQ(seed, 0u);
  EXPECT_EQ(parse_seed("18446744073709551615", &seed), "");
  EXPECT_EQ(seed, UINT64_MAX);
}

TEST(NumberOption, RefusesNegativeOverflowAndNonNumbers) {
  for (const char* bad : {"-3", "18446744073709551616", "abc", "3.5", "1e3"}) {
    uint64_t seed = 7;
    const std::string error = parse_seed(bad, &seed);
    EXPECT_NE(error.find("--seed"), std::string::npos) << bad << ": " << error;
    EXPECT_NE(error.find(std::string("'") + bad + "'"), std::string::npos) << error;
    EXPECT_EQ(seed, 7u) << bad;  // untouched
  }
}

TEST(NumberOption, NarrowTypesGetTheirOwnMaximum) {
  CLI::App app;
  uint16_t small = 0;
  app.add_option("--n", small)->check(whole_number_of<uint16_t>());
  std::vector<std::string> args = {"65536", "--n"};
  EXPECT_THROW(app.parse(args), CLI::ValidationError);
}

}  // namespace
}  // namespace psoloc
