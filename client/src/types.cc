#include "psoloc/client/types.h"
#include "psoloc/client/session.h"
#include "psoloc/client/session_info.h"

namespace psoloc::client {

std::string_view to_string(LocalizationStatus status) {
  switch (status) {
    case LocalizationStatus::kUnspecified:
      return "unspecified";
    case LocalizationStatus::kNeedMoreData:
      return "need_more_data";
    case LocalizationStatus::kLocalized:
      return "localized";
    case LocalizationStatus::kUnverified:
      return "unverified";
    case LocalizationStatus::kLost:
      return "lost";
    case LocalizationStatus::kAmbiguous:
      return "ambiguous";
    case LocalizationStatus::kRejected:
      return "rejected";
  }
  return "unspecified";
}

std::string_view to_string(SessionState state) {
  switch (state) {
    case SessionState::kConnecting:
      return "connecting";
    case SessionState::kConnected:
      return "connected";
    case SessionState::kReconnecting:
      return "reconnecting";
    case SessionState::kFailed:
      return "failed";
    case SessionState::kClosed:
      return "closed";
  }
  return "unknown";
}

std::string_view to_string(ServerSessionState state) {
  switch (state) {
    case ServerSessionState::kOpen:
      return "open";
    case ServerSessionState::kStreaming:
      return "streaming";
    case ServerSessionState::kUnspecified:
      break;
  }
  return "unspecified";
}

}  // namespace psoloc::client
