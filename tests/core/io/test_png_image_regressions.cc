// Regression tests for inputs found by the fuzzers (tests/fuzz/), one per finding.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "core/io/png_image.h"
#include "tests/support/largest_allocation.h"

namespace psoloc {
namespace {

using ::testing::HasSubstr;

constexpr size_t kSmallAllocationBytes = 64 << 20;

// fuzz_map_server_map: a 68-byte PNG (IHDR 30000 x 30000 RGBA, one tiny IDAT)
// made the reader allocate 3.6 GB for pixels the file cannot hold.
constexpr uint8_t kHugeHeaderPng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
    0x44, 0x52, 0x00, 0x00, 0x75, 0x30, 0x00, 0x00, 0x75, 0x30, 0x08, 0x06, 0x00, 0x00,
    0x00, 0x66, 0x27, 0xf8, 0xba, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
    0x9c, 0x63, 0x60, 0x80, 0x01, 0x00, 0x00, 0x0a, 0x00, 0x01, 0x7f, 0x80, 0x74, 0x5e,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
};

std::string_view huge_header_png() {
  return {reinterpret_cast<const char*>(kHugeHeaderPng), sizeof(kHugeHeaderPng)};
}

TEST(PngImageRegressions, HeaderClaimingMorePixelsThanTheDataCanHoldIsRefused) {
  const testing::LargestAllocation largest;
  const Result<Image8> image = parse_png(huge_header_png(), "big.png");
  ASSERT_FALSE(image.ok());
  EXPECT_THAT(image.error(), HasSubstr("big.png: corrupt PNG image"));
  EXPECT_LT(largest.bytes(), kSmallAllocationBytes);
}

TEST(PngImageRegressions, FileReaderAppliesTheSameBound) {
  const std::string path = ::testing::TempDir() + "psoloc_huge_header.png";
  std::ofstream(path, std::ios::binary) << huge_header_png();
  const testing::LargestAllocation largest;
  const Result<Image8> image = read_png(path);
  ASSERT_FALSE(image.ok());
  EXPECT_THAT(image.error(), HasSubstr("corrupt PNG image"));
  EXPECT_LT(largest.bytes(), kSmallAllocationBytes);
}

}  // namespace
}  // namespace psoloc
