#pragma once

// What every psoloc figure must have, read from its SVG (tools/psoloc/render draws
// them so): a <g class="axes"> whose axis titles (the 12 px texts of that group)
// are at least two, each with a unit in square brackets ("x [m]", "scan [index]"),
// and a <g class="legend"> with at least one entry. Used on the figures the benches
// write and on the checked-in docs/results figures.

#include <regex>
#include <string>
#include <vector>

namespace psoloc::testing {

// The texts of every <g class="NAME"> ... </g> (groups are not nested in these figures).
inline std::vector<std::string> group_texts(const std::string& svg, const std::string& name,
                                            const std::string& font_size = "") {
  std::vector<std::string> texts;
  const std::string open = "<g class=\"" + name + "\">";
  static const std::regex text_element("<text[^>]*?font-size=\"([0-9.]+)\"[^>]*>([^<]*)</text>");
  for (size_t at = svg.find(open); at != std::string::npos; at = svg.find(open, at + 1)) {
    const size_t end = svg.find("</g>", at);
    const std::string group =
        svg.substr(at, end == std::string::npos ? std::string::npos : end - at);
    for (std::sregex_iterator it(group.begin(), group.end(), text_element), last; it != last;
         ++it) {
      if (!font_size.empty() && std::stod((*it)[1].str()) != std::stod(font_size)) continue;
      texts.push_back((*it)[2].str());
    }
  }
  return texts;
}

// "" when the figure has metric axes and a legend, else what is missing.
inline std::string figure_defects(const std::string& svg) {
  std::string defects;
  if (svg.find("<g class=\"axes\">") == std::string::npos) defects += "no axes group; ";
  const std::vector<std::string> titles = group_texts(svg, "axes", "12");
  if (titles.size() < 2) defects += "fewer than two axis titles; ";
  static const std::regex unit(".*\\[[^\\]]+\\].*");
  for (const std::string& title : titles) {
    if (!std::regex_match(title, unit)) defects += "axis title without a [unit]: '" + title + "'; ";
  }
  if (group_texts(svg, "legend").empty()) defects += "no legend entry; ";
  return defects;
}

}  // namespace psoloc::testing
