#include "core/io/png_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

namespace psoloc {
namespace {

TEST(PngImage, RoundTripKeepsChannels) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "psoloc_round_trip.png";
  for (int channels = 1; channels <= 4; ++channels) {
    Image8 image;
    image.width = 3;
    image.height = 2;
    image.channels = channels;
    for (int i = 0; i < 6 * channels; ++i) image.pixels.push_back(static_cast<uint8_t>(i * 37 + 5));
    if (channels == 2 || channels == 4) {
      for (int i = channels - 1; i < 6 * channels; i += channels) image.pixels[i] = 255;
    }
    ASSERT_TRUE(write_png(path, image).ok());
    auto read = read_png(path);
    ASSERT_TRUE(read.ok()) << read.error();
    EXPECT_EQ(read->channels, channels);
    EXPECT_EQ(read->width, 3);
    EXPECT_EQ(read->height, 2);
    EXPECT_EQ(read->pixels, image.pixels) << channels;
  }
  std::filesystem::remove(path);
}

TEST(PngImage, MissingFileNamesIt) {
  auto read = read_png("/nonexistent/psoloc.png");
  ASSERT_FALSE(read.ok());
  EXPECT_THAT(read.error(), ::testing::HasSubstr("/nonexistent/psoloc.png"));
}

}  // namespace
}  // namespace psoloc
