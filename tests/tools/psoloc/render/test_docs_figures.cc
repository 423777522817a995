// Every figure checked in under docs/results (the benches' and psoloc render's)
// has metric axes with units and a legend, and no two of its texts overlap. A PNG
// there is the rasterized copy of the SVG of the same name beside it, which is the
// one checked.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/figure_check.h"
#include "tests/support/source_dir.h"
#include "tools/psoloc/render/text_box.h"

namespace psoloc {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DocsFigures, EveryResultsFigureHasUnitAxesALegendAndNoOverlappingText) {
  const std::filesystem::path results = testing::source_dir() / "docs" / "results";
  ASSERT_TRUE(std::filesystem::is_directory(results)) << results;
  size_t checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(results)) {
    const std::filesystem::path& path = entry.path();
    if (path.extension() == ".png") {
      std::filesystem::path svg = path;
      svg.replace_extension(".svg");
      EXPECT_TRUE(std::filesystem::exists(svg))
          << path << ": a PNG figure needs its SVG source beside it (" << svg.filename() << ")";
      continue;
    }
    if (path.extension() != ".svg") continue;
    const std::string svg = read_text(path);
    EXPECT_EQ(testing::figure_defects(svg), "")
        << path << " (stale? regenerate it with the command its report names)";
    const auto overlap = first_overlap(svg_text_boxes(svg));
    EXPECT_FALSE(overlap.has_value())
        << path << ": '" << overlap->first.text << "' overlaps '" << overlap->second.text << "'";
    ++checked;
  }
  EXPECT_GE(checked, 10u) << "docs/results holds fewer figures than the benches write";
}

TEST(DocsFigures, TheCheckFailsOnAFigureWithoutUnitsOrLegend) {
  const std::string plain =
      "<svg><g class=\"axes\"><text x=\"1\" y=\"1\" font-size=\"12.00\">scan</text>"
      "<text x=\"1\" y=\"9\" font-size=\"12.00\">error [m]</text></g></svg>";
  const std::string defects = testing::figure_defects(plain);
  EXPECT_NE(defects.find("without a [unit]: 'scan'"), std::string::npos) << defects;
  EXPECT_NE(defects.find("no legend"), std::string::npos) << defects;
  EXPECT_NE(testing::figure_defects("<svg></svg>").find("no axes"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
