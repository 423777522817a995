#pragma once

// One line of the CSV files psoloc writes (reports, hypotheses): fields split on
// commas, a trailing comma giving an empty last field. No quoting: the only quoted
// column (the report's `rejection`) is the last one, and readers look columns up by
// header name before it.

#include <string>
#include <vector>

namespace psoloc {

std::vector<std::string> split_csv_line(const std::string& line);

// The index of the header's column `name`, or -1 when the header has none.
int csv_column(const std::vector<std::string>& header, const std::string& name);

}  // namespace psoloc
