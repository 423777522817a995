#include "tools/lab/report/verdict.h"

#include <algorithm>
#include <cmath>

#include "tools/lab/report/report_writer.h"

namespace psoloc {

double reproduction_tolerance(double paper, double floor) {
  return std::max(kReproducedRelative * std::abs(paper), floor);
}

std::string reproduction_verdict(double measured, double paper, double tolerance, int decimals,
                                 const std::string& cause) {
  if (!std::isfinite(measured) || !std::isfinite(paper)) return "no comparison";
  const std::string numbers = fixed(measured, decimals) + " vs " + fixed(paper, decimals);
  const std::string band = "+-" + fixed(tolerance, decimals);
  if (std::abs(measured - paper) <= tolerance) {
    return "reproduced (" + numbers + ", within " + band + ")";
  }
  if (!cause.empty())
    return "differs because " + cause + " (" + numbers + ", tolerance " + band + ")";
  return std::string("not reproduced: ") + (measured > paper ? "higher" : "lower") + " (" +
         numbers + ", tolerance " + band + ")";
}

}  // namespace psoloc
