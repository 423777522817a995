#pragma once

// PNG reader (libpng's simplified API). Keeps the file's channels: gray, gray +
// alpha, RGB or RGBA; palettes are expanded, 16-bit samples reduced to 8 bits.

#include <filesystem>

#include "core/common/result.h"
#include "core/io/image.h"

namespace psoloc {

// Errors name the file: "map.png: not a PNG image: ...".
Result<Image8> read_png(const std::filesystem::path& path);

// Writes an 8-bit PNG with image.channels channels (tests and tools).
Status write_png(const std::filesystem::path& path, const Image8& image);

}  // namespace psoloc
