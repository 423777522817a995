#include "core/common/close_matches.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("negat", "negate"), 1u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

const std::vector<std::string> kKeys = {"seed",
                                        "optimizer.kind",
                                        "optimizer.pso.population",
                                        "optimizer.ga.population",
                                        "optimizer.pso.inertia",
                                        "alm.max_repeats"};

TEST(CloseMatches, FindsTheKeyByItsLastPartAndByTypos) {
  EXPECT_EQ(close_matches("population", kKeys),
            (std::vector<std::string>{"optimizer.pso.population", "optimizer.ga.population"}));
  EXPECT_EQ(close_matches("optimizer.pso.populaton", kKeys).front(), "optimizer.pso.population");
  EXPECT_EQ(close_matches("sed", kKeys), std::vector<std::string>{"seed"});
  EXPECT_EQ(close_matches("alm.max_repeat", kKeys), std::vector<std::string>{"alm.max_repeats"});
}

TEST(CloseMatches, SuggestsNothingUnrelated) {
  EXPECT_TRUE(close_matches("walls", kKeys).empty());
  EXPECT_TRUE(close_matches("x", kKeys).empty());
  EXPECT_EQ(did_you_mean({}), "");
}

TEST(CloseMatches, NearestFirstAtMostTheLimit) {
  const std::vector<std::string> names = {"abcdef", "abcdxx", "abcdex", "zzzzzz"};
  EXPECT_EQ(close_matches("abcdef", names, 2), (std::vector<std::string>{"abcdef", "abcdex"}));
  EXPECT_EQ(did_you_mean({"a", "b", "c"}), "; did you mean a, b or c?");
  EXPECT_EQ(did_you_mean({"a"}), "; did you mean a?");
}

}  // namespace
}  // namespace psoloc
