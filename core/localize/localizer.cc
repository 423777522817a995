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

}  // namespace psoloc
