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

namespace {

std::string dash_attribute(const std::string& dash) {
  return dash.empty() ? std::string() : " stroke-dasharray=\"" + svg_escape(dash) + "\"";
}

const char* anchor_name(TextAnchor anchor) {
  switch (anchor) {
    case TextAnchor::kMiddle:
      return "middle";
    case TextAnchor::kEnd:
      return "end";
    case TextAnchor::kStart:
      break;
  }
  return "start";
}

}  // namespace

SvgCanvas::SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max,
                     double pixels_per_m, double margin_px)
    : SvgCanvas(world_min, world_max, pixels_per_m,
                Margins{std::max(0.0, margin_px), std::max(0.0, margin_px),
                        std::max(0.0, margin_px), std::max(0.0, margin_px)}) {}

SvgCanvas::SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max,
                     double pixels_per_m, const Margins& margins)
    : world_min_(world_min),
      world_max_(world_max),
      pixels_per_m_(pixels_per_m > 0.0 && std::isfinite(pixels_per_m) ? pixels_per_m : 100.0),
      margins_(margins) {
  const Eigen::Vector2d extent = (world_max_ - world_min_).cwiseMax(Eigen::Vector2d(1e-3, 1e-3));
  width_px_ = extent.x() * pixels_per_m_ + margins_.left_px + margins_.right_px;
  height_px_ = extent.y() * pixels_per_m_ + margins_.top_px + margins_.bottom_px;
}

Eigen::Vector2d SvgCanvas::to_px(const Eigen::Vector2d& world) const {
  return {margins_.left_px + (world.x() - world_min_.x()) * pixels_per_m_,
          margins_.top_px + (world_max_.y() - world.y()) * pixels_per_m_};
}

void SvgCanvas::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& color,
                     double width_px, const std::string& dash) {
  const Eigen::Vector2d p = to_px(a);
  const Eigen::Vector2d q = to_px(b);
  line_px(p.x(), p.y(), q.x(), q.y(), color, width_px, dash);
}

void SvgCanvas::line_px(double x0, double y0, double x1, double y1, const std::string& color,
                        double width_px, const std::string& dash) {
  body_ += "<line x1=\"" + px(x0) + "\" y1=\"" + px(y0) + "\" x2=\"" + px(x1) + "\" y2=\"" +
           px(y1) + "\" stroke=\"" + svg_escape(color) + "\" stroke-width=\"" + px(width_px) +
           "\"" + dash_attribute(dash) + " stroke-linecap=\"round\"/>\n";
}

void SvgCanvas::polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color,
                         double width_px, double min_step_px, const std::string& dash) {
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
           "\" stroke-width=\"" + px(width_px) + "\"" + dash_attribute(dash) +
           " stroke-linejoin=\"round\"/>\n";
}

void SvgCanvas::polygon(const std::vector<Eigen::Vector2d>& points, const std::string& fill,
                        const std::string& stroke, double stroke_px, double opacity,
                        const std::string& dash) {
  std::string list;
  for (const Eigen::Vector2d& w : points) {
    const Eigen::Vector2d p = to_px(w);
    list += px(p.x()) + "," + px(p.y()) + " ";
  }
  body_ += "<polygon points=\"" + list + "\" fill=\"" + svg_escape(fill) + "\" stroke=\"" +
           svg_escape(stroke) + "\" stroke-width=\"" + px(stroke_px) + "\" fill-opacity=\"" +
           px(opacity) + "\"" + dash_attribute(dash) + "/>\n";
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

void SvgCanvas::marker(const Eigen::Vector2d& center, MarkerShape shape, double size_px,
                       const std::string& color, bool filled) {
  const Eigen::Vector2d c = to_px(center);
  marker_px(c.x(), c.y(), shape, size_px, color, filled);
}

void SvgCanvas::marker_px(double x, double y, MarkerShape shape, double size_px,
                          const std::string& color, bool filled) {
  const double r = size_px / 2.0;
  const std::string paint = " fill=\"" + (filled ? svg_escape(color) : std::string("white")) +
                            "\" stroke=\"" + svg_escape(color) + "\" stroke-width=\"" +
                            px(std::max(1.0, size_px / 5.0)) + "\"/>\n";
  switch (shape) {
    case MarkerShape::kCircle:
      body_ += "<circle class=\"marker\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"" + px(r) +
               "\"" + paint;
      break;
    case MarkerShape::kSquare:
      body_ += "<rect class=\"marker\" x=\"" + px(x - r) + "\" y=\"" + px(y - r) + "\" width=\"" +
               px(2 * r) + "\" height=\"" + px(2 * r) + "\"" + paint;
      break;
    case MarkerShape::kDiamond:
      body_ += "<polygon class=\"marker\" points=\"" + px(x) + "," + px(y - r) + " " + px(x + r) +
               "," + px(y) + " " + px(x) + "," + px(y + r) + " " + px(x - r) + "," + px(y) + "\"" +
               paint;
      break;
    case MarkerShape::kTriangle:
      body_ += "<polygon class=\"marker\" points=\"" + px(x) + "," + px(y - r) + " " + px(x + r) +
               "," + px(y + r) + " " + px(x - r) + "," + px(y + r) + "\"" + paint;
      break;
    case MarkerShape::kCross:
      line_px(x - r, y - r, x + r, y + r, color, std::max(1.0, size_px / 5.0));
      line_px(x - r, y + r, x + r, y - r, color, std::max(1.0, size_px / 5.0));
      break;
  }
}

void SvgCanvas::ellipse(const Eigen::Vector2d& center, double a_m, double b_m, double angle_rad,
                        const std::string& stroke, double stroke_px, const std::string& dash) {
  const Eigen::Vector2d c = to_px(center);
  body_ += "<ellipse cx=\"" + px(c.x()) + "\" cy=\"" + px(c.y()) + "\" rx=\"" +
           px(a_m * pixels_per_m_) + "\" ry=\"" + px(b_m * pixels_per_m_) +
           "\" transform=\"rotate(" + px(-rad_to_deg(angle_rad)) + " " + px(c.x()) + " " +
           px(c.y()) + ")\" fill=\"none\" stroke=\"" + svg_escape(stroke) + "\" stroke-width=\"" +
           px(stroke_px) + "\"" + dash_attribute(dash) + "/>\n";
}

void SvgCanvas::rect_px(double x, double y, double w, double h, const std::string& fill,
                        const std::string& stroke, double stroke_px, double fill_opacity) {
  body_ += "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(w) + "\" height=\"" +
           px(h) + "\" fill=\"" + svg_escape(fill) + "\" fill-opacity=\"" + px(fill_opacity) +
           "\" stroke=\"" + svg_escape(stroke.empty() ? "none" : stroke) + "\" stroke-width=\"" +
           px(stroke_px) + "\"/>\n";
}

void SvgCanvas::text(const Eigen::Vector2d& at, const std::string& text, double size_px,
                     const std::string& color) {
  const Eigen::Vector2d p = to_px(at);
  text_px(p.x(), p.y(), text, size_px, color);
}

void SvgCanvas::text_px(double x_px, double y_px, const std::string& text, double size_px,
                        const std::string& color, TextAnchor anchor, double rotate_deg) {
  std::string transform;
  if (rotate_deg != 0.0) {
    transform = " transform=\"rotate(" + px(rotate_deg) + " " + px(x_px) + " " + px(y_px) + ")\"";
  }
  body_ += "<text x=\"" + px(x_px) + "\" y=\"" + px(y_px) + "\" font-family=\"" + kFontFamily +
           "\" font-size=\"" + px(size_px) + "\" text-anchor=\"" + anchor_name(anchor) +
           "\" fill=\"" + svg_escape(color) + "\"" + transform + ">" + svg_escape(text) +
           "</text>\n";
  text_boxes_.push_back(text_box(x_px, y_px, text, size_px, static_cast<int>(anchor), rotate_deg));
}

bool SvgCanvas::label(const Eigen::Vector2d& at, const std::string& text, double size_px,
                      const std::string& color) {
  const Eigen::Vector2d p = to_px(at);
  const double w = text_width_px(text, size_px);
  // Directions as (dx, dy) unit steps; the baseline point is chosen so the box sits
  // on that side of the anchor with a gap.
  static constexpr double kDirections[8][2] = {{1, -1}, {1, 1},  {-1, -1}, {-1, 1},
                                               {1, 0},  {-1, 0}, {0, -1},  {0, 1}};
  for (const double distance : {0.6 * size_px, 2.2 * size_px}) {
    for (const auto& d : kDirections) {
      const double cx = p.x() + d[0] * (distance + w / 2.0);
      const double cy = p.y() + d[1] * (distance + 0.5 * size_px);
      const double x = cx - w / 2.0;
      const double y = cy + 0.3 * size_px;  // baseline for a box centred on cy
      const TextBox box = text_box(x, y, text, size_px, 0, 0.0);
      if (box.x0 < plot_left_px() || box.x1 > plot_right_px() || box.y0 < plot_top_px() ||
          box.y1 > plot_bottom_px()) {
        continue;
      }
      bool free = true;
      for (const TextBox& other : text_boxes_) {
        if (box.overlaps(other)) {
          free = false;
          break;
        }
      }
      if (!free) continue;
      if (distance > size_px) {
        // A leader line from the anchor to the box's nearest edge.
        const double ex = std::clamp(p.x(), box.x0, box.x1);
        const double ey = std::clamp(p.y(), box.y0, box.y1);
        line_px(p.x(), p.y(), ex, ey, color, 0.8);
      }
      text_px(x, y, text, size_px, color);
      return true;
    }
  }
  return false;
}

void SvgCanvas::group_begin(const std::string& css_class) {
  body_ += "<g class=\"" + svg_escape(css_class) + "\">\n";
}

void SvgCanvas::group_end() { body_ += "</g>\n"; }

void SvgCanvas::png_image(const Pose2& origin, double width_m, double height_m,
                          std::span<const uint8_t> png_bytes) {
  const Eigen::Vector2d pivot = to_px(origin.translation());
  std::string transform;
  if (origin.theta != 0.0) {
    // SVG's y axis points down, so a counter-clockwise yaw is a negative SVG angle.
    transform = " transform=\"rotate(" + px(-rad_to_deg(origin.theta)) + " " + px(pivot.x()) + " " +
                px(pivot.y()) + ")\"";
  }
  // image-rendering: "pixelated" for browsers, "optimizeSpeed" for librsvg (--png):
  // both mean nearest-neighbour, so each cell is a crisp square.
  body_ += "<image x=\"" + px(pivot.x()) + "\" y=\"" + px(pivot.y() - height_m * pixels_per_m_) +
           "\" width=\"" + px(width_m * pixels_per_m_) + "\" height=\"" +
           px(height_m * pixels_per_m_) + "\"" + transform +
           " preserveAspectRatio=\"none\" image-rendering=\"optimizeSpeed\" "
           "style=\"image-rendering:pixelated\" href=\"data:image/png;base64," +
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
