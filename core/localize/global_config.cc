#include "core/localize/global_config.h"

namespace psoloc {

Result<GlobalTracker> parse_global_tracker(const std::string& name) {
  if (name == "alm") return GlobalTracker::kAlm;
  if (name == "mcl") return GlobalTracker::kMcl;
  return make_error("unknown global tracker '" + name + "' (expected alm or mcl)");
}

std::string to_string(GlobalTracker tracker) {
  return tracker == GlobalTracker::kAlm ? "alm" : "mcl";
}

}  // namespace psoloc
