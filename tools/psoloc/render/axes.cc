#include "tools/psoloc/render/axes.h"

#include <cmath>

#include "tools/psoloc/render/ticks.h"

namespace psoloc {

void draw_metric_axes(SvgCanvas& canvas, const std::string& x_title, const std::string& y_title) {
  canvas.group_begin("axes");
  const double left = canvas.plot_left_px();
  const double right = canvas.plot_right_px();
  const double top = canvas.plot_top_px();
  const double bottom = canvas.plot_bottom_px();
  const Eigen::Vector2d lo = canvas.world_min();
  const Eigen::Vector2d hi = canvas.world_max();
  // Ticks per axis from the pixels available: a label needs about 60 px.
  const int x_target = std::max(2, static_cast<int>((right - left) / 90.0));
  const int y_target = std::max(2, static_cast<int>((bottom - top) / 60.0));
  const double x_step = nice_step(lo.x(), hi.x(), x_target);
  const double y_step = nice_step(lo.y(), hi.y(), y_target);
  for (const double x : nice_ticks(lo.x(), hi.x(), x_target)) {
    const double p = canvas.to_px({x, lo.y()}).x();
    canvas.line_px(p, top, p, bottom, "#e0e0e0", 0.6);
    canvas.line_px(p, bottom, p, bottom + 5.0, kOkabeBlack, 1.0);
    canvas.text_px(p, bottom + 17.0, tick_label(x, x_step), kTickFontPx, kOkabeBlack,
                   TextAnchor::kMiddle);
  }
  for (const double y : nice_ticks(lo.y(), hi.y(), y_target)) {
    const double p = canvas.to_px({lo.x(), y}).y();
    canvas.line_px(left, p, right, p, "#e0e0e0", 0.6);
    canvas.line_px(left - 5.0, p, left, p, kOkabeBlack, 1.0);
    canvas.text_px(left - 8.0, p + 4.0, tick_label(y, y_step), kTickFontPx, kOkabeBlack,
                   TextAnchor::kEnd);
  }
  canvas.rect_px(left, top, right - left, bottom - top, "none", kOkabeBlack, 1.0, 0.0);
  canvas.text_px((left + right) / 2.0, bottom + 36.0, x_title, kAxisTitleFontPx, kOkabeBlack,
                 TextAnchor::kMiddle);
  canvas.text_px(16.0, (top + bottom) / 2.0, y_title, kAxisTitleFontPx, kOkabeBlack,
                 TextAnchor::kMiddle, -90.0);
  canvas.group_end();
}

double draw_scale_bar(SvgCanvas& canvas, double x_px, double y_px, double max_width_px) {
  const double ppm = canvas.pixels_per_m();
  const double plot_width_m = (canvas.plot_right_px() - canvas.plot_left_px()) / ppm;
  double length_m = nice_step(0.0, plot_width_m, 5);
  while (length_m * ppm > max_width_px && length_m > 1e-6) length_m = nice_step(0.0, length_m, 2);
  const double w = length_m * ppm;
  const double bar_y = y_px + 20.0;
  canvas.group_begin("scale-bar");
  canvas.text_px(x_px + w / 2.0, y_px + 12.0, tick_label(length_m, length_m) + " m", kTickFontPx,
                 kOkabeBlack, TextAnchor::kMiddle);
  canvas.rect_px(x_px, bar_y, w, 5.0, kOkabeBlack, kOkabeBlack, 0.5);
  canvas.line_px(x_px, bar_y - 3.0, x_px, bar_y + 8.0, kOkabeBlack, 1.0);
  canvas.line_px(x_px + w, bar_y - 3.0, x_px + w, bar_y + 8.0, kOkabeBlack, 1.0);
  canvas.group_end();
  return 30.0;
}

}  // namespace psoloc
