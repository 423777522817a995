#pragma once

// SvgCanvas: an SVG document over a world rectangle (metres, y up), drawn in
// pixels (y down), with margins around the plot area for axes, title and legend.
// Every text it draws is remembered as a box, so labels can be placed where they
// overlap no other text (label()).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/render/text_box.h"

namespace psoloc {

struct Margins {
  double left_px = 20.0;
  double top_px = 20.0;
  double right_px = 20.0;
  double bottom_px = 20.0;
};

enum class TextAnchor { kStart, kMiddle, kEnd };

class SvgCanvas {
 public:
  // world_min/world_max: the plot area (m); pixels_per_m > 0; margin around it (px).
  SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max, double pixels_per_m,
            double margin_px = 20.0);
  SvgCanvas(const Eigen::Vector2d& world_min, const Eigen::Vector2d& world_max, double pixels_per_m,
            const Margins& margins);

  Eigen::Vector2d to_px(const Eigen::Vector2d& world) const;
  double width_px() const { return width_px_; }
  double height_px() const { return height_px_; }
  double pixels_per_m() const { return pixels_per_m_; }
  const Eigen::Vector2d& world_min() const { return world_min_; }
  const Eigen::Vector2d& world_max() const { return world_max_; }
  const Margins& margins() const { return margins_; }
  // The plot area in pixels: left, top, right, bottom.
  double plot_left_px() const { return margins_.left_px; }
  double plot_top_px() const { return margins_.top_px; }
  double plot_right_px() const { return width_px_ - margins_.right_px; }
  double plot_bottom_px() const { return height_px_ - margins_.bottom_px; }

  // dash: an SVG stroke-dasharray ("6 3"), "" for a solid stroke.
  void line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::string& color,
            double width_px, const std::string& dash = "");
  void line_px(double x0, double y0, double x1, double y1, const std::string& color,
               double width_px, const std::string& dash = "");
  // An open path through `points`; vertices less than min_step_px from the last
  // drawn one are skipped (a 13 000-scan trajectory stays a small file).
  void polyline(const std::vector<Eigen::Vector2d>& points, const std::string& color,
                double width_px, double min_step_px = 1.0, const std::string& dash = "");
  void polygon(const std::vector<Eigen::Vector2d>& points, const std::string& fill,
               const std::string& stroke, double stroke_px, double opacity = 1.0,
               const std::string& dash = "");
  void diamond(const Eigen::Vector2d& center, double radius_px, const std::string& fill);
  void circle(const Eigen::Vector2d& center, double radius_px, const std::string& fill,
              double opacity = 1.0);
  // A marker of `size_px` across: filled, or hollow (white inside, coloured ring).
  void marker(const Eigen::Vector2d& center, MarkerShape shape, double size_px,
              const std::string& color, bool filled);
  void marker_px(double x_px, double y_px, MarkerShape shape, double size_px,
                 const std::string& color, bool filled);
  // An ellipse with semi-axes a_m, b_m, the first along `angle_rad` (world frame).
  void ellipse(const Eigen::Vector2d& center, double a_m, double b_m, double angle_rad,
               const std::string& stroke, double stroke_px, const std::string& dash = "");
  void rect_px(double x_px, double y_px, double w_px, double h_px, const std::string& fill,
               const std::string& stroke, double stroke_px, double fill_opacity = 1.0);

  void text(const Eigen::Vector2d& at, const std::string& text, double size_px,
            const std::string& color);
  // Text in pixel coordinates (titles, legends, tick labels); rotate_deg turns it
  // about its anchor point (-90 = reading upwards, for a y axis label).
  void text_px(double x_px, double y_px, const std::string& text, double size_px,
               const std::string& color, TextAnchor anchor = TextAnchor::kStart,
               double rotate_deg = 0.0);
  // A label near `at` placed where it overlaps no text drawn so far and stays in
  // the plot area: tried at eight directions and two distances (the far ones get a
  // leader line). False, and nothing drawn, when no place is free.
  bool label(const Eigen::Vector2d& at, const std::string& text, double size_px,
             const std::string& color);
  // A <g class="css_class"> around what is drawn until group_end() (axes, legend:
  // named parts a reader, or a test, can find).
  void group_begin(const std::string& css_class);
  void group_end();

  // The boxes of every text drawn so far, in drawing order.
  const std::vector<TextBox>& text_boxes() const { return text_boxes_; }

  // A width_m x height_m PNG whose lower-left corner is at `origin` and whose x axis
  // points along origin.theta (a map_server grid with a yawed origin). Drawn with
  // nearest-neighbour scaling so grid cells stay crisp.
  void png_image(const Pose2& origin, double width_m, double height_m,
                 std::span<const uint8_t> png_bytes);

  // The complete document.
  std::string str() const;

 private:
  Eigen::Vector2d world_min_;
  Eigen::Vector2d world_max_;
  double pixels_per_m_;
  Margins margins_;
  double width_px_;
  double height_px_;
  std::string body_;
  std::vector<TextBox> text_boxes_;
};

// &, <, >, " and ' escaped for SVG text and attributes.
std::string svg_escape(const std::string& text);
std::string base64_encode(std::span<const uint8_t> bytes);
// Coordinates with two decimals ("12.35"), enough for pixels.
std::string px(double value);

}  // namespace psoloc
