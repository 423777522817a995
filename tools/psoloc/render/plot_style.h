#pragma once

// The one figure style of psoloc and psoloc-lab: the Okabe-Ito palette (safe for
// the common colour-vision deficiencies, Okabe & Ito 2008) paired with dash
// patterns and marker shapes, so every series also reads in greyscale; one
// generic font stack (no font files to embed; every SVG viewer resolves it).

#include <cstddef>
#include <string>

namespace psoloc {

inline constexpr const char* kFontFamily = "DejaVu Sans, Liberation Sans, Arial, sans-serif";

// Okabe-Ito.
inline constexpr const char* kOkabeBlack = "#000000";
inline constexpr const char* kOkabeOrange = "#E69F00";
inline constexpr const char* kOkabeSkyBlue = "#56B4E9";
inline constexpr const char* kOkabeGreen = "#009E73";
inline constexpr const char* kOkabeYellow = "#F0E442";
inline constexpr const char* kOkabeBlue = "#0072B2";
inline constexpr const char* kOkabeVermillion = "#D55E00";
inline constexpr const char* kOkabePurple = "#CC79A7";

// Roles every figure shares: the truth is dark blue and solid, the estimate
// vermillion and dashed (dark vs mid grey in greyscale, and the dash tells them apart).
inline constexpr const char* kTruthColor = kOkabeBlue;
inline constexpr const char* kEstimateColor = kOkabeVermillion;
inline constexpr const char* kScanColor = kOkabeGreen;
inline constexpr const char* kSwarmColor = kOkabeSkyBlue;
inline constexpr const char* kHypothesisColor = kOkabePurple;
inline constexpr const char* kCornerColor = kOkabeOrange;
inline constexpr const char* kTruthDash = "";
inline constexpr const char* kEstimateDash = "6 3";

enum class MarkerShape { kCircle, kSquare, kDiamond, kTriangle, kCross };

// Series i of a chart: colour, dash and marker cycle together, so series stay
// distinct without colour.
struct SeriesStyle {
  std::string color;
  std::string dash;  // SVG stroke-dasharray, "" = solid
  MarkerShape marker = MarkerShape::kCircle;
};
SeriesStyle series_style(size_t index);

}  // namespace psoloc
