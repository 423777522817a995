#pragma once

// PNG reader (libpng's simplified API). Keeps the file's channels: gray, gray +
// alpha, RGB or RGBA; palettes are expanded, 16-bit samples reduced to 8 bits.

#include <filesystem>
#include <string>
#include <string_view>

#include "core/common/result.h"
#include "core/io/image.h"

namespace psoloc {

// Errors name the file: "map.png: not a PNG image: ...".
Result<Image8> read_png(const std::filesystem::path& path);
// The same from bytes in memory (fuzzing, maps inside other files); `name` prefixes errors.
Result<Image8> parse_png(std::string_view bytes, const std::string& name);

// Writes an 8-bit PNG with image.channels channels (tests and tools).
Status write_png(const std::filesystem::path& path, const Image8& image);
// The same PNG as bytes in memory (the HTTP view sends grids this way).
Result<std::string> encode_png(const Image8& image);

}  // namespace psoloc
