#include "tools/psoloc/render/svg_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace psoloc {

std::string px(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", std::isfinite(value) ? value : 0.0);
  return buffer;
}

std::string svg_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64_encode(std::span<const uint8_t> bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint32_t{bytes[i]} << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

SvgCanvas::SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max,
                     double pixels_per_m, double margin_px)
    : world_min_(world_min),
      world_max_(world_max),
      pixels_per_m_(pixels_per_m > 0.0 && std::isfinite(pixels_per_m) ? pixels_per_m : 100.0),
      margin_px_(std::max(0.0, margin_px)) {
  const Eigen::Vector2d extent = (world_max_ - world_min_).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  width_px_ = extent.x() * pixels_per_m_ + 2.0 * margin_px_;
  height_px_ = extent.y() * pixels_per_m_ + 2.0 * margin_px_;
}

Eigen::Vector2d SvgCanvas::to_px(const Eigen::Vector2d& world) const {
  return {margin_px_ + (world.x() - world_min_.x()) * pixels_per_m_,
          margin_px_ + (world_max_.y() - world.y()) * pixels_per_m_};
}

void SvgCanvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& color,
                     double width_px) {
  const Eigen::Vector2d p = to_px(a);
  const Eigen::Vector2d q = to_px(b);
  body_ += "<line x1=\"" + px(p.x()) + "\" y1=\"" + px(p.y()) + "\" x2=\"" + px(q.x()) +
           "\" y2=\"" + px(q.y()) + "\" stroke=\"" + svg_escape(color) + "\" stroke-width=\"" +
           px(width_px) + "\" stroke-linecap=\"round\"/>\n";
}

void SvgCanvas::polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color,
                         double width_px, double min_step_px) {
  if (points.size() < 2) return;
  // Appends only: GCC 12 warns (-Wrestrict, a false positive) on "x" + str chains.
  std::string list;
  Eigen::Vector2d last = to_px(points.front());
  list.append(px(last.x())).append(",").append(px(last.y()));
  for (size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d p = to_px(points[i]);
    // The last vertex is always drawn, so the path ends where it should.
    if ((p - last).norm() < min_step_px && i + 1 < points.size()) continue;
    list.append(" ").append(px(p.x())).append(",").append(px(p.y()));
    last = p;
  }
  body_ += "<polyline points=\"" + list + "\" fill=\"none\" stroke=\"" + svg_escape(color) +
           "\" stroke-width=\"" + px(width_px) + "\" stroke-linejoin=\"round\"/>\n";
}

void SvgCanvas::polygon(const std::vector<Eigen::Vector2d>& points, const std::string& fill,
                        const std::string& stroke, double stroke_px, double opacity) {
  std::string list;
  for (const Eigen::Vector2d& w : points) {
    const Eigen::Vector2d p = to_px(w);
    list += px(p.x()) + "," + px(p.y()) + " ";
  }
  body_ += "<polygon points=\"" + list + "\" fill=\"" + svg_escape(fill) + "\" stroke=\"" +
           svg_escape(stroke) + "\" stroke-width=\"" + px(stroke_px) + "\" fill-opacity=\"" +
           px(opacity) + "\"/>\n";
}

void SvgCanvas::diamond(const Eigen::Vector2d& center, double radius_px, const std::string& fill) {
  const Eigen::Vector2d c = to_px(center);
  const double r = radius_px;
  body_ += "<polygon class=\"diamond\" points=\"" + px(c.x()) + "," + px(c.y() - r) + " " +
           px(c.x() + r) + "," + px(c.y()) + " " + px(c.x()) + "," + px(c.y() + r) + " " +
           px(c.x() - r) + "," + px(c.y()) + "\" fill=\"" + svg_escape(fill) + "\"/>\n";
}

void SvgCanvas::circle(const Eigen::Vector2d& center, double radius_px, const std::string& fill,
                       double opacity) {
  const Eigen::Vector2d c = to_px(center);
  body_ += "<circle cx=\"" + px(c.x()) + "\" cy=\"" + px(c.y()) + "\" r=\"" + px(radius_px) +
           "\" fill=\"" + svg_escape(fill) + "\" fill-opacity=\"" + px(opacity) + "\"/>\n";
}

void SvgCanvas::text(const Eigen::Vector2d& at, const std::string& text, double size_px,
                     const std::string& color) {
  const Eigen::Vector2d p = to_px(at);
  text_px(p.x(), p.y(), text, size_px, color);
}

void SvgCanvas::text_px(double x_px, double y_px, const std::string& text, double size_px,
                        const std::string& color) {
  body_ += "<text x=\"" + px(x_px) + "\" y=\"" + px(y_px) + "\" font-family=\"sans-serif\"" +
           " font-size=\"" + px(size_px) + "\" fill=\"" + svg_escape(color) + "\">" +
           svg_escape(text) + "</text>\n";
}

void SvgCanvas::png_image(const Pose2& origin, double width_m, double height_m,
                          std::span<const uint8_t> png_bytes) {
  const Eigen::Vector2d pivot = to_px(origin.translation());
  std::string transform;
  if (origin.theta != 0.0) {
    // SVG's y axis points down, so a counter-clockwise yaw is a negative SVG angle.
    transform = " transform=\"rotate(" + px(-rad_to_deg(origin.theta)) + " " + px(pivot.x()) + " " +
                px(pivot.y()) + ")\"";
  }
  body_ += "<image x=\"" + px(pivot.x()) + "\" y=\"" + px(pivot.y() - height_m * pixels_per_m_) +
           "\" width=\"" + px(width_m * pixels_per_m_) + "\" height=\"" +
           px(height_m * pixels_per_m_) + "\"" + transform +
           " preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" "
           "href=\"data:image/png;base64," +
           base64_encode(png_bytes) + "\"/>\n";
}

std::string SvgCanvas::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         px(width_px_) + "\" height=\"" + px(height_px_) + "\" viewBox=\"0 0 " + px(width_px_) +
         " " + px(height_px_) + "\">\n<rect x=\"0\" y=\"0\" width=\"" + px(width_px_) +
         "\" height=\"" + px(height_px_) + "\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace psoloc
