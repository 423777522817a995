#include "core/map/map.h"

namespace psoloc {

Status validate(const Map& map) {
  return std::visit([](const auto& m) { return validate(m); }, map);
}

}  // namespace psoloc
