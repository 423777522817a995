// Regression tests for inputs found by the fuzzers (tests/fuzz/), one per finding.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/io/pgm_image.h"
#include "tests/support/largest_allocation.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;

constexpr size_t kSmallAllocationBytes = 1 << 20;

// fuzz_map_server_map: a 20-byte P5 header claiming 30000 x 30000 pixels made
// parse_pgm allocate 900 MB before it found the pixel data missing.
TEST(PgmImageRegressions, TruncatedBinaryHeaderDoesNotAllocateTheClaimedSize) {
  const testing::LargestAllocation largest;
  const Result<Image8> image = parse_pgm("P5 30000 30000 255\n", "big.pgm");
  ASSERT_FALSE(image.ok());
  EXPECT_THAT(image.error(), HasSubstr("big.pgm: truncated pixel data"));
  EXPECT_LT(largest.bytes(), kSmallAllocationBytes);
}

// The same for the ASCII form: every value takes at least one byte.
TEST(PgmImageRegressions, TruncatedAsciiHeaderDoesNotAllocateTheClaimedSize) {
  const testing::LargestAllocation largest;
  const Result<Image8> image = parse_pgm("P2 30000 30000 255\n0 1 2\n", "big.pgm");
  ASSERT_FALSE(image.ok());
  EXPECT_THAT(image.error(), HasSubstr("big.pgm: truncated pixel data"));
  EXPECT_LT(largest.bytes(), kSmallAllocationBytes);
}

// A complete ASCII image still parses.
TEST(PgmImageRegressions, CompleteAsciiImageStillParses) {
  const Result<Image8> image = parse_pgm("P2 3 1 9\n1 2 3", "dense.pgm");
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->pixels.size(), 3u);
}

}  // namespace
}  // namespace psoloc
