#include "core/io/pgm_image.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace psoloc {
namespace {

// Header tokenizer: whitespace-separated tokens, `#` to end of line is a comment.
class HeaderReader {
 public:
  explicit HeaderReader(std::string_view bytes) : bytes_(bytes) {}

  bool next_number(long* value) {
    skip_space_and_comments();
    if (pos_ >= bytes_.size() || !std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      return false;
    }
    long v = 0;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      v = v * 10 + (bytes_[pos_] - '0');
      if (v > 1'000'000'000L) return false;
      ++pos_;
    }
    *value = v;
    return true;
  }
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  size_t pos() const { return pos_; }
  void advance(size_t n) { pos_ += n; }

 private:
  std::string_view bytes_;
  size_t pos_ = 0;
};

}  // namespace

Result<Image8> parse_pgm(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5')) {
    return make_error(name + ": not a PGM image (expected magic P2 or P5)");
  }
  const bool binary = bytes[1] == '5';
  HeaderReader reader(bytes);
  reader.advance(2);
  long width = 0;
  long height = 0;
  long maxval = 0;
  if (!reader.next_number(&width) || width <= 0) return make_error(name + ": bad PGM width");
  if (!reader.next_number(&height) || height <= 0) return make_error(name + ": bad PGM height");
  if (!reader.next_number(&maxval) || maxval <= 0 || maxval > 255) {
    return make_error(name + ": bad PGM maxval (expected 1..255; 16-bit PGM is not supported)");
  }
  if (width * height > (1L << 30)) return make_error(name + ": PGM image too large");
  Image8 image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;
  const size_t count = static_cast<size_t>(width) * static_cast<size_t>(height);
  // Check the data is there before allocating: a 20-byte header must not cost a
  // gigabyte (found by tests/fuzz/fuzz_map_server_map.cc).
  if (!binary && count > bytes.size() - reader.pos()) {  // every value takes >= 1 byte
    return make_error(name + ": truncated pixel data: expected " + std::to_string(count) +
                      " values in " + std::to_string(bytes.size() - reader.pos()) + " bytes");
  }
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    const size_t start = reader.pos() + 1;
    const size_t available = bytes.size() > start ? bytes.size() - start : 0;
    if (reader.pos() >= bytes.size() ||
        !std::isspace(static_cast<unsigned char>(bytes[reader.pos()])) || available < count) {
      return make_error(name + ": truncated pixel data: expected " + std::to_string(count) +
                        " bytes, got " + std::to_string(available));
    }
  }
  image.pixels.resize(count);
  if (binary) {
    const size_t start = reader.pos() + 1;
    for (size_t i = 0; i < count; ++i) image.pixels[i] = static_cast<uint8_t>(bytes[start + i]);
  } else {
    for (size_t i = 0; i < count; ++i) {
      long v = 0;
      if (!reader.next_number(&v)) {
        reader.skip_space_and_comments();
        if (reader.pos() >= bytes.size()) {
          return make_error(name + ": truncated pixel data: expected " + std::to_string(count) +
                            " values, got " + std::to_string(i));
        }
        return make_error(name + ": pixel " + std::to_string(i) + " is not a number");
      }
      if (v > maxval) {
        return make_error(name + ": pixel " + std::to_string(i) + " value " + std::to_string(v) +
                          " exceeds maxval " + std::to_string(maxval));
      }
      image.pixels[i] = static_cast<uint8_t>(v);
    }
  }
  if (maxval != 255) {
    for (uint8_t& v : image.pixels) {
      v = static_cast<uint8_t>(std::min<long>(255, (v * 255L + maxval / 2) / maxval));
    }
  }
  return image;
}

Result<Image8> read_pgm(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string() + ": cannot open");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_pgm(buffer.str(), path.string());
}

Status write_pgm(const std::filesystem::path& path, int width, int height,
                 const std::vector<uint8_t>& gray) {
  if (width <= 0 || height <= 0 ||
      gray.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    return make_error(path.string() + ": write_pgm: pixel count does not match " +
                      std::to_string(width) + " x " + std::to_string(height));
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) return make_error(path.string() + ": cannot open for writing");
  out << "P5\n# psoloc\n" << width << " " << height << "\n255\n";
  out.write(reinterpret_cast<const char*>(gray.data()), static_cast<std::streamsize>(gray.size()));
  if (!out) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace psoloc
