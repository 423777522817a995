// The integrity bench's hypotheses figure: AMBIGUOUS scans are visible (a status
// band, not markers on the axis), the hypothesis count has its own panel, and the
// figure has unit axes, a legend and no overlapping text.

#include "tools/lab/integrity/hypotheses_figure.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/support/figure_check.h"
#include "tools/psoloc/render/text_box.h"

namespace psoloc {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

// Ten AMBIGUOUS scans with two look-alike hypotheses, then ten LOCALIZED ones.
std::vector<JudgedScan> twin_then_fixed() {
  std::vector<JudgedScan> scans;
  for (int i = 0; i < 20; ++i) {
    JudgedScan s;
    s.truth = Pose2(1.0 + 0.1 * i, 1.0, 0.0);
    PoseHypothesis right{Pose2(s.truth.x + 0.01, 1.0, 0.0)};
    PoseHypothesis twin{Pose2(5.0 - s.truth.x, 3.0, kPi)};
    if (i < 10) {
      s.result.status = LocalizationStatus::kAmbiguous;
      right.share = twin.share = 0.5;
      s.result.hypotheses = {right, twin};
    } else {
      s.result.status = LocalizationStatus::kLocalized;
      s.result.has_pose = true;
      s.result.pose = right.pose;
      right.share = 1.0;
      s.result.hypotheses = {right};
    }
    scans.push_back(s);
  }
  return scans;
}

TEST(HypothesesFigure, StatusBandShowsAmbiguousScansAndCountHasItsPanel) {
  const std::string svg = hypotheses_figure_svg("twins", twin_then_fixed());
  EXPECT_EQ(testing::figure_defects(svg), "");
  // The band: one cell run per status, both in the legend.
  ASSERT_NE(svg.find("<g class=\"band\">"), std::string::npos);
  const std::string band = svg.substr(svg.find("<g class=\"band\">"));
  EXPECT_GE(count(band.substr(0, band.find("</g>")), "<rect"), 3u);  // 2 runs + frame
  const std::vector<std::string> legend = testing::group_texts(svg, "legend");
  for (const char* entry : {"AMBIGUOUS", "LOCALIZED", "hypothesis 1", "hypothesis 2",
                            "LOCALIZED pose", "number of hypotheses"}) {
    EXPECT_NE(std::find(legend.begin(), legend.end(), entry), legend.end()) << entry;
  }
  // A status that never occurs is not in the legend.
  EXPECT_EQ(std::find(legend.begin(), legend.end(), "LOST"), legend.end());
  const std::vector<std::string> titles = testing::group_texts(svg, "axes", "12");
  EXPECT_NE(std::find(titles.begin(), titles.end(), "hypotheses [count]"), titles.end());
  const auto overlap = first_overlap(svg_text_boxes(svg));
  EXPECT_FALSE(overlap.has_value()) << overlap->first.text << " / " << overlap->second.text;
}

}  // namespace
}  // namespace psoloc
