#include "core/io/png_image.h"

#include <png.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>

namespace psoloc {
namespace {

png_uint_32 format_for(int channels) {
  switch (channels) {
    case 1:
      return PNG_FORMAT_GRAY;
    case 2:
      return PNG_FORMAT_GA;
    case 3:
      return PNG_FORMAT_RGB;
    default:
      return PNG_FORMAT_RGBA;
  }
}

// The most pixel bytes `input_bytes` of PNG can decode to: deflate expands at most
// 1032:1, and unpacking 1-bit palette samples to RGBA at most 32x more. A header
// claiming more is lying; refusing it keeps a 68-byte file from allocating 3.6 GB
// (found by tests/fuzz/fuzz_map_server_map.cc).
size_t max_decoded_bytes(size_t input_bytes) { return (input_bytes + 1024) * 1032 * 32; }

// Decodes an image whose header png_image_begin_read_* has read from `input_bytes`
// bytes; frees `png`.
Result<Image8> finish_read(png_image& png, size_t input_bytes, const std::string& name) {
  const bool color = (png.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  Image8 image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.channels = (color ? 3 : 1) + (alpha ? 1 : 0);
  // Same 8-bit layout as the file: no linear/sRGB conversion happens for 8-bit data.
  png.format = format_for(image.channels);
  if (static_cast<size_t>(png.width) * png.height > (size_t{1} << 30)) {
    png_image_free(&png);
    return make_error(name + ": PNG image too large");
  }
  if (PNG_IMAGE_SIZE(png) > max_decoded_bytes(input_bytes)) {
    png_image_free(&png);
    return make_error(name + ": corrupt PNG image: " + std::to_string(png.width) + " x " +
                      std::to_string(png.height) + " pixels cannot come from " +
                      std::to_string(input_bytes) + " bytes");
  }
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    return make_error(name + ": corrupt PNG image: " + message);
  }
  return image;
}

}  // namespace

Result<Image8> read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    return make_error(path.string() + ": not a readable PNG image: " + png.message);
  }
  std::error_code error;
  const uintmax_t file_bytes = std::filesystem::file_size(path, error);
  return finish_read(png, error ? SIZE_MAX / (1032 * 32) - 1024 : static_cast<size_t>(file_bytes),
                     path.string());
}

Result<Image8> parse_png(std::string_view bytes, const std::string& name) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0) {
    return make_error(name + ": not a readable PNG image: " + png.message);
  }
  return finish_read(png, bytes.size(), name);
}

namespace {

// The image's header for libpng's simplified writer; an error when the buffer does not
// match the dimensions.
Result<png_image> writer_header(const Image8& image) {
  if (image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) *
                                 static_cast<size_t>(image.channels)) {
    return make_error("bad image dimensions");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = format_for(image.channels);
  return png;
}

}  // namespace

Status write_png(const std::filesystem::path& path, const Image8& image) {
  Result<png_image> png = writer_header(image);
  if (!png.ok()) return make_error(path.string() + ": write_png: " + png.error());
  if (png_image_write_to_file(&*png, path.c_str(), 0, image.pixels.data(), 0, nullptr) == 0) {
    return make_error(path.string() + ": cannot write PNG: " + png->message);
  }
  return Status::Ok();
}

Result<std::string> encode_png(const Image8& image) {
  Result<png_image> png = writer_header(image);
  if (!png.ok()) return make_error("encode_png: " + png.error());
  // First call sizes the buffer, second fills it.
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&*png, nullptr, &size, 0, image.pixels.data(), 0, nullptr) == 0) {
    return make_error(std::string("encode_png: ") + png->message);
  }
  std::string bytes(size, '\0');
  if (png_image_write_to_memory(&*png, bytes.data(), &size, 0, image.pixels.data(), 0, nullptr) ==
      0) {
    return make_error(std::string("encode_png: ") + png->message);
  }
  bytes.resize(size);
  return bytes;
}

}  // namespace psoloc
