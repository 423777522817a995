#pragma once

// PGM (netpbm graymap) reader and writer: P2 (ASCII) and P5 (binary), maxval up to
// 255, `#` comments anywhere in the header. A maxval below 255 is rescaled to
// 0..255 so thresholds mean the same as for a full-range image.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"
#include "core/io/image.h"

namespace psoloc {

// Errors name the file: "map.pgm: truncated pixel data: expected 12 bytes, got 7".
Result<Image8> read_pgm(const std::filesystem::path& path);
Result<Image8> parse_pgm(std::string_view bytes, const std::string& name);

// Writes a binary P5 graymap (maxval 255); gray is row-major, row 0 at the top.
Status write_pgm(const std::filesystem::path& path, int width, int height,
                 const std::vector<uint8_t>& gray);

}  // namespace psoloc
