#include "core/io/png_image.h"

#include <png.h>

#include <cstring>
#include <string>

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

}  // namespace

Result<Image8> read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    return make_error(path.string() + ": not a readable PNG image: " + png.message);
  }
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
    return make_error(path.string() + ": PNG image too large");
  }
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    return make_error(path.string() + ": corrupt PNG image: " + message);
  }
  return image;
}

Status write_png(const std::filesystem::path& path, const Image8& image) {
  if (image.channels < 1 || image.channels > 4 ||
      image.pixels.size() != static_cast<size_t>(image.width) * static_cast<size_t>(image.height) *
                                 static_cast<size_t>(image.channels)) {
    return make_error(path.string() + ": write_png: bad image dimensions");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = format_for(image.channels);
  if (png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), 0, nullptr) == 0) {
    return make_error(path.string() + ": cannot write PNG: " + png.message);
  }
  return Status::Ok();
}

}  // namespace psoloc
