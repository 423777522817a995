#include "server/storage/map_file.h"

#include <zlib.h>

#include <cstring>

#include <fmt/format.h>

namespace psoloc {

namespace {

constexpr char kMagic[8] = {'P', 'S', 'O', 'L', 'M', 'A', 'P', '\0'};

void put_le(std::string* out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xffU));
}

uint64_t get_le(const std::string& in, size_t offset, int bytes) {
  uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) {
    value |= uint64_t{static_cast<unsigned char>(in[offset + static_cast<size_t>(i)])} << (8 * i);
  }
  return value;
}

uint32_t crc32_of(const std::string& payload) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed large payloads in chunks.
  size_t offset = 0;
  while (offset < payload.size()) {
    const size_t chunk = std::min<size_t>(payload.size() - offset, 1U << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(payload.data() + offset),
                static_cast<uInt>(chunk));
    offset += chunk;
  }
  return static_cast<uint32_t>(crc);
}

}  // namespace

std::string encode_map_file(const v1::Map& map) {
  const std::string payload = map.SerializeAsString();
  std::string out(kMagic, sizeof(kMagic));
  put_le(&out, kMapFileVersion, 4);
  put_le(&out, crc32_of(payload), 4);
  put_le(&out, payload.size(), 8);
  out += payload;
  return out;
}

Result<v1::Map> decode_map_file(const std::string& bytes) {
  if (bytes.size() < kMapFileHeaderBytes) {
    return make_error(
        fmt::format("truncated header ({} bytes, need {})", bytes.size(), kMapFileHeaderBytes));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) return make_error("bad magic");
  const uint64_t version = get_le(bytes, 8, 4);
  if (version != kMapFileVersion) {
    return make_error(
        fmt::format("unknown format version {} (this server reads {})", version, kMapFileVersion));
  }
  const auto crc = static_cast<uint32_t>(get_le(bytes, 12, 4));
  const uint64_t length = get_le(bytes, 16, 8);
  if (length != bytes.size() - kMapFileHeaderBytes) {
    return make_error(fmt::format("payload is {} bytes, header says {}",
                                  bytes.size() - kMapFileHeaderBytes, length));
  }
  const std::string payload = bytes.substr(kMapFileHeaderBytes);
  if (crc32_of(payload) != crc) return make_error("CRC mismatch");
  v1::Map map;
  if (!map.ParseFromString(payload)) return make_error("payload is not a psoloc.v1.Map");
  return map;
}

}  // namespace psoloc
