#include "core/io/compressed_input.h"

#include <array>
#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filter/lzma.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <cstdio>
#include <exception>
#include <string_view>

namespace psoloc {
namespace {

enum class Compression { kNone, kGzip, kXz };

Compression detect(std::string_view data) {
  if (data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f &&
      static_cast<unsigned char>(data[1]) == 0x8b) {
    return Compression::kGzip;
  }
  constexpr std::array<unsigned char, 6> kXzMagic = {0xfd, '7', 'z', 'X', 'Z', 0x00};
  if (data.size() >= kXzMagic.size()) {
    bool match = true;
    for (size_t i = 0; i < kXzMagic.size(); ++i) {
      match = match && static_cast<unsigned char>(data[i]) == kXzMagic[i];
    }
    if (match) return Compression::kXz;
  }
  return Compression::kNone;
}

Result<std::string> read_raw(const std::filesystem::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return make_error(path.string() + ": cannot open file");
  std::string data;
  std::array<char, 1 << 16> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), file)) > 0) data.append(buffer.data(), n);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return make_error(path.string() + ": read error");
  return data;
}

}  // namespace

Result<std::string> read_whole_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return make_error(path.string() + ": is a directory, not a file");
  }
  Result<std::string> raw = read_raw(path);
  if (!raw.ok()) return raw;
  const Compression compression = detect(*raw);
  if (compression == Compression::kNone) return raw;

  namespace io = boost::iostreams;
  std::string out;
  // Decompressed text is typically 5-10x the compressed size.
  out.reserve(raw->size() * 8);
  try {
    io::filtering_istream in;
    if (compression == Compression::kGzip) {
      in.push(io::gzip_decompressor());
    } else {
      in.push(io::lzma_decompressor());
    }
    in.push(io::array_source(raw->data(), raw->size()));
    io::copy(in, io::back_inserter(out));
  } catch (const std::exception& e) {
    const char* kind = compression == Compression::kGzip ? "gzip" : "xz";
    return make_error(path.string() + ": " + kind + " data is corrupt or truncated (" + e.what() +
                      ")");
  }
  return out;
}

}  // namespace psoloc
