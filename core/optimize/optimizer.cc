#include "core/optimize/optimizer.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

namespace psoloc {
namespace {

// Concatenates with append: `"literal" + std::string` trips GCC 12's -Wrestrict
// false positive under -O3 -Werror.
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string text;
  for (std::string_view part : parts) text.append(part);
  return text;
}

}  // namespace

double wrap_periodic(double value, double lo, double hi) {
  if (value >= lo && value < hi) return value;
  if (!std::isfinite(value)) return value;
  const double width = hi - lo;
  double offset = std::fmod(value - lo, width);
  if (offset < 0.0) offset += width;
  const double wrapped = lo + offset;
  // Rounding can land exactly on hi (e.g. offset = width - 1 ulp); hi is lo.
  return wrapped < hi ? wrapped : lo;
}

Status validate(const SearchBox& box) {
  const Eigen::Index dims = box.lower.size();
  if (dims == 0) return make_error("box.lower is empty: the search box needs >= 1 dimension");
  if (box.upper.size() != dims) {
    return make_error(cat({"box.upper has ", std::to_string(box.upper.size()),
                           " entries, box.lower has ", std::to_string(dims)}));
  }
  if (static_cast<Eigen::Index>(box.periodic.size()) != dims) {
    return make_error(cat({"box.periodic has ", std::to_string(box.periodic.size()),
                           " entries, box.lower has ", std::to_string(dims)}));
  }
  for (Eigen::Index d = 0; d < dims; ++d) {
    const std::string index = cat({"[", std::to_string(d), "]"});
    if (!std::isfinite(box.lower[d]) || !std::isfinite(box.upper[d])) {
      return make_error(cat({"box.lower", index, " and box.upper", index, " must be finite"}));
    }
    if (!(box.upper[d] > box.lower[d])) {
      return make_error(
          cat({"box.upper", index, " (", std::to_string(box.upper[d]), ") must be > box.lower",
               index, " (", std::to_string(box.lower[d]), ")"}));
    }
  }
  return Status::Ok();
}

Status validate(const OptimizationProblem& problem) {
  if (Status status = validate(problem.box); !status.ok()) return status;
  if (!problem.objective) return make_error("objective is empty");
  return Status::Ok();
}

}  // namespace psoloc
