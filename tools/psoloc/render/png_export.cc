#include "tools/psoloc/render/png_export.h"

#include <cmath>

#ifdef PSOLOC_WITH_RSVG
#include <cairo.h>
#include <librsvg/rsvg.h>
#endif

namespace psoloc {

#ifdef PSOLOC_WITH_RSVG

namespace {

// A larger raster is a mistake (a scale typo), not a figure: 16384^2 RGBA is 1 GiB.
constexpr double kMaxSidePx = 16384.0;

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string take_message(GError* error) {
  std::string message = error != nullptr && error->message != nullptr ? error->message : "unknown";
  if (error != nullptr) g_error_free(error);
  return message;
}

}  // namespace

bool png_export_available() { return true; }

Result<std::string> svg_to_png(const std::string& svg, double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    return make_error("png scale is " + std::to_string(scale) + ", must be > 0");
  }
  GError* error = nullptr;
  RsvgHandle* handle =
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error);
  if (handle == nullptr) return make_error("SVG could not be parsed: " + take_message(error));
  double width = 0.0;
  double height = 0.0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle, &width, &height)) {
    g_object_unref(handle);
    return make_error("SVG has no width/height in pixels to rasterize at");
  }
  width = std::ceil(width * scale);
  height = std::ceil(height * scale);
  if (!(width >= 1.0 && height >= 1.0 && width <= kMaxSidePx && height <= kMaxSidePx)) {
    g_object_unref(handle);
    return make_error("PNG would be " + std::to_string(width) + " x " + std::to_string(height) +
                      " px; each side must be in [1, 16384]");
  }
  cairo_surface_t* surface = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, static_cast<int>(width), static_cast<int>(height));
  cairo_t* cr = cairo_create(surface);
  const RsvgRectangle viewport{0.0, 0.0, width, height};
  const bool drawn = rsvg_handle_render_document(handle, cr, &viewport, &error) != 0;
  std::string message = drawn ? "" : take_message(error);
  cairo_destroy(cr);
  std::string png;
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (drawn) status = cairo_surface_write_to_png_stream(surface, append_bytes, &png);
  cairo_surface_destroy(surface);
  g_object_unref(handle);
  if (!drawn) return make_error("SVG could not be rendered: " + message);
  if (status != CAIRO_STATUS_SUCCESS) {
    return make_error(std::string("PNG could not be encoded: ") + cairo_status_to_string(status));
  }
  return png;
}

#else

bool png_export_available() { return false; }

Result<std::string> svg_to_png(const std::string& /*svg*/, double /*scale*/) {
  return make_error(
      "PNG output is unavailable: psoloc was built without librsvg and cairo. Install "
      "librsvg2-dev and libcairo2-dev (scripts/install-deps.sh) and reconfigure CMake, or "
      "write SVG (drop --png)");
}

#endif

}  // namespace psoloc
