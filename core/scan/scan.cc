#include "core/scan/scan.h"

#include <cmath>

namespace psoloc {

bool Laser::is_return(size_t i) const {
  const float r = ranges_m[i];
  return std::isfinite(r) && r >= range_min_m && r < range_max_m;
}

Status validate(const Scan& scan) {
  if (scan_rules::Refusal r = scan_rules::check_scan(scan)) return make_error(*r);
  return Status::Ok();
}

}  // namespace psoloc
