#pragma once

// SvgCanvas: an SVG document over a world rectangle (metres, y up), drawn in
// pixels (y down). The scene renderer and the bench's figures draw through it.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"

namespace psoloc {

class SvgCanvas {
 public:
  // world_min/world_max: the drawn rectangle (m); pixels_per_m > 0; margin around it (px).
  SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max, double pixels_per_m,
            double margin_px = 20.0);

  Eigen::Vector2d to_px(const Eigen::Vector2d& world) const;
  double width_px() const { return width_px_; }
  double height_px() const { return height_px_; }
  double pixels_per_m() const { return pixels_per_m_; }

  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& color,
            double width_px);
  // An open path through `points`; vertices less than min_step_px from the last
  // drawn one are skipped (a 13 000-scan trajectory stays a small file).
  void polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color,
                double width_px, double min_step_px = 1.0);
  void polygon(const std::vector<Eigen::Vector2d>& points, const std::string& fill,
               const std::string& stroke, double stroke_px, double opacity = 1.0);
  void diamond(const Eigen::Vector2d& center, double radius_px, const std::string& fill);
  void circle(const Eigen::Vector2d& center, double radius_px, const std::string& fill,
              double opacity = 1.0);
  void text(const Eigen::Vector2d& at, const std::string& text, double size_px,
            const std::string& color);
  // A width_m x height_m PNG whose lower-left corner is at `origin` and whose x axis
  // points along origin.theta (a map_server grid with a yawed origin).
  void png_image(const Pose2& origin, double width_m, double height_m,
                 std::span<const uint8_t> png_bytes);
  // Text in pixel coordinates (titles, legends).
  void text_px(double x_px, double y_px, const std::string& text, double size_px,
               const std::string& color);

  // The complete document.
  std::string str() const;

 private:
  Eigen::Vector2d world_min_;
  Eigen::Vector2d world_max_;
  double pixels_per_m_;
  double margin_px_;
  double width_px_;
  double height_px_;
  std::string body_;
};

// &, <, >, " and ' escaped for SVG text and attributes.
std::string svg_escape(const std::string& text);
std::string base64_encode(std::span<const uint8_t> bytes);
// Coordinates with two decimals ("12.35"), enough for pixels.
std::string px(double value);

}  // namespace psoloc
