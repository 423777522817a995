#include "tools/psoloc/render/text_box.h"

#include <cmath>
#include <cstdlib>

namespace psoloc {

namespace {

// Above the baseline (ascent) and below it (descent), in em.
constexpr double kAscentEm = 0.8;
constexpr double kDescentEm = 0.25;
constexpr double kAdvanceEm = 0.6;

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const size_t begin = at + key.size();
  const size_t end = tag.find('"', begin);
  return end == std::string::npos ? "" : tag.substr(begin, end - begin);
}

std::string unescape(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '&') {
      out += text[i];
      continue;
    }
    const size_t end = text.find(';', i);
    if (end == std::string::npos) {
      out += text[i];
      continue;
    }
    const std::string entity = text.substr(i + 1, end - i - 1);
    out += entity == "amp" ? "&" : entity == "lt" ? "<" : entity == "gt" ? ">" : "?";
    i = end;
  }
  return out;
}

}  // namespace

double text_width_px(const std::string& text, double size_px) {
  size_t code_points = 0;
  for (const char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++code_points;
  }
  return kAdvanceEm * size_px * static_cast<double>(code_points);
}

TextBox text_box(double x_px, double y_px, const std::string& text, double size_px, int anchor,
                 double rotate_deg) {
  const double w = text_width_px(text, size_px);
  // Along the text direction: [-a, b] from the anchor; across: ascent above, descent below.
  const double along0 = anchor == 0 ? 0.0 : anchor == 1 ? -w / 2.0 : -w;
  const double along1 = along0 + w;
  const double up = kAscentEm * size_px;
  const double down = kDescentEm * size_px;
  TextBox box;
  box.text = text;
  const int quarter = static_cast<int>(std::lround(rotate_deg / 90.0)) & 3;
  switch (quarter) {
    case 0:
      box = {x_px + along0, y_px - up, x_px + along1, y_px + down, text};
      break;
    case 3:  // -90: reads upwards, the text's "up" points to -x
      box = {x_px - up, y_px - along1, x_px + down, y_px - along0, text};
      break;
    case 1:  // +90: reads downwards
      box = {x_px - down, y_px + along0, x_px + up, y_px + along1, text};
      break;
    default:  // 180
      box = {x_px - along1, y_px - down, x_px - along0, y_px + up, text};
  }
  return box;
}

std::vector<TextBox> svg_text_boxes(const std::string& svg) {
  std::vector<TextBox> boxes;
  for (size_t at = svg.find("<text"); at != std::string::npos; at = svg.find("<text", at + 1)) {
    const size_t tag_end = svg.find('>', at);
    const size_t close = svg.find("</text>", at);
    if (tag_end == std::string::npos || close == std::string::npos) break;
    const std::string tag = svg.substr(at, tag_end - at);
    const std::string content = unescape(svg.substr(tag_end + 1, close - tag_end - 1));
    const double x = std::atof(attribute(tag, "x").c_str());
    const double y = std::atof(attribute(tag, "y").c_str());
    const std::string size_text = attribute(tag, "font-size");
    const double size = size_text.empty() ? 16.0 : std::atof(size_text.c_str());
    const std::string anchor_text = attribute(tag, "text-anchor");
    const int anchor = anchor_text == "middle" ? 1 : anchor_text == "end" ? 2 : 0;
    double rotate = 0.0;
    const std::string transform = attribute(tag, "transform");
    if (const size_t r = transform.find("rotate("); r != std::string::npos) {
      rotate = std::atof(transform.c_str() + r + 7);
    }
    boxes.push_back(text_box(x, y, content, size, anchor, rotate));
  }
  return boxes;
}

std::optional<std::pair<TextBox, TextBox>> first_overlap(const std::vector<TextBox>& boxes) {
  for (size_t i = 0; i < boxes.size(); ++i) {
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      if (boxes[i].overlaps(boxes[j])) return std::make_pair(boxes[i], boxes[j]);
    }
  }
  return std::nullopt;
}

}  // namespace psoloc
