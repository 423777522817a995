#include "tools/psoloc/render/plot_style.h"

#include <array>

namespace psoloc {

SeriesStyle series_style(size_t index) {
  // Ordered so neighbours differ in lightness: blue (dark), orange (light),
  // vermillion (mid), green, purple, sky blue, black. Yellow is left out: it
  // vanishes on white.
  static const std::array<const char*, 7> kColors = {kOkabeBlue,  kOkabeOrange, kOkabeVermillion,
                                                     kOkabeGreen, kOkabePurple, kOkabeSkyBlue,
                                                     kOkabeBlack};
  static const std::array<const char*, 4> kDashes = {"", "7 3", "2 2", "8 3 2 3"};
  static const std::array<MarkerShape, 5> kMarkers = {MarkerShape::kCircle, MarkerShape::kSquare,
                                                      MarkerShape::kTriangle, MarkerShape::kDiamond,
                                                      MarkerShape::kCross};
  return {kColors[index % kColors.size()], kDashes[index % kDashes.size()],
          kMarkers[index % kMarkers.size()]};
}

}  // namespace psoloc
