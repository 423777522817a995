#pragma once

// Reads a whole file into memory, transparently decompressing gzip (.gz) and xz
// (.xz) files. The format is detected from the magic bytes, not the extension, so
// a misnamed file still reads.

#include <filesystem>
#include <string>

#include "core/common/result.h"

namespace psoloc {

// The file's (decompressed) contents. Errors name the file, e.g.
// "intel.clf.xz: xz data is corrupt".
Result<std::string> read_whole_file(const std::filesystem::path& path);

}  // namespace psoloc
