#pragma once

// Image8: an 8-bit raster as read from PGM or PNG, row 0 at the top (file order).

#include <cstdint>
#include <vector>

namespace psoloc {

struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 1;             // 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  std::vector<uint8_t> pixels;  // row-major, interleaved channels, size width * height * channels

  const uint8_t* pixel(int col, int row) const {
    return pixels.data() +
           (static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)) *
               static_cast<size_t>(channels);
  }
};

}  // namespace psoloc
