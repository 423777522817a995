#include "core/localize/localizer.h"

namespace psoloc {

std::string to_string(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kNeedMoreData:
      return "NEED_MORE_DATA";
    case LocalizationStatus::kLocalized:
      return "LOCALIZED";
    case LocalizationStatus::kUnverified:
      return "UNVERIFIED";
    case LocalizationStatus::kLost:
      return "LOST";
    case LocalizationStatus::kAmbiguous:
      return "AMBIGUOUS";
    case LocalizationStatus::kRejected:
      return "REJECTED";
  }
  return "UNKNOWN";
}

Status Localizer::set_pose_hint(const Pose2&, const PoseCovariance&) {
  return make_error(
      "pose hints need the global localizer (global.enabled true, optimizer pso, ga or geo: the "
      "default); this session's localizer has no hinted search");
}

}  // namespace psoloc
