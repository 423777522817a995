#include "core/io/pgm_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace psoloc {
namespace {

using ::testing::HasSubstr;

TEST(PgmImage, ParsesP5AndP2) {
  auto p5 = parse_pgm(std::string("P5 2 1 255\n") + '\x07' + '\xfe', "a.pgm");
  ASSERT_TRUE(p5.ok()) << p5.error();
  EXPECT_EQ(p5->pixels, (std::vector<uint8_t>{7, 254}));
  auto p2 = parse_pgm("P2\n#c\n2 2\n255\n1 2\n3 255\n", "b.pgm");
  ASSERT_TRUE(p2.ok()) << p2.error();
  EXPECT_EQ(p2->width, 2);
  EXPECT_EQ(p2->pixels, (std::vector<uint8_t>{1, 2, 3, 255}));
}

TEST(PgmImage, RejectsBadHeadersAndData) {
  EXPECT_THAT(parse_pgm("P6\n1 1\n255\n", "c.pgm").error(), HasSubstr("c.pgm: not a PGM"));
  EXPECT_THAT(parse_pgm("P5\n1 1\n65535\n", "c.pgm").error(), HasSubstr("maxval"));
  EXPECT_THAT(parse_pgm("P5\n0 1\n255\n", "c.pgm").error(), HasSubstr("width"));
  EXPECT_THAT(parse_pgm("P5\n2 2\n255\nab", "c.pgm").error(),
              HasSubstr("c.pgm: truncated pixel data: expected 4 bytes, got 2"));
  EXPECT_THAT(parse_pgm("P2\n2 1\n9\n3 10\n", "c.pgm").error(), HasSubstr("exceeds maxval"));
  EXPECT_THAT(parse_pgm("P2\n2 1\n9\n3 x\n", "c.pgm").error(), HasSubstr("not a number"));
}

TEST(PgmImage, WriteReadRoundTrip) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "psoloc_round_trip.pgm";
  const std::vector<uint8_t> gray = {0, 10, 205, 254, 255, 1};
  ASSERT_TRUE(write_pgm(path, 3, 2, gray).ok());
  auto image = read_pgm(path);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width, 3);
  EXPECT_EQ(image->height, 2);
  EXPECT_EQ(image->pixels, gray);
  EXPECT_FALSE(write_pgm(path, 2, 2, gray).ok());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace psoloc
