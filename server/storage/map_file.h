#pragma once

// The on-disk form of one stored map: a 24-byte little-endian header, then the
// serialized psoloc.v1.Map.
//   bytes 0-7   magic "PSOLMAP\0"
//   bytes 8-11  format version (1)
//   bytes 12-15 CRC-32 (zlib) of the payload
//   bytes 16-23 payload length
// A truncated, corrupt or unknown-version file decodes to an error, never a crash.

#include <cstdint>
#include <string>

#include "core/common/result.h"
#include "psoloc/v1/map_service.pb.h"

namespace psoloc {

inline constexpr uint32_t kMapFileVersion = 1;
inline constexpr size_t kMapFileHeaderBytes = 24;

std::string encode_map_file(const v1::Map& map);
Result<v1::Map> decode_map_file(const std::string& bytes);

}  // namespace psoloc
