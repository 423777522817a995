#pragma once

// Session ids: 128 random bits as 32 lowercase hex digits. Random (not a counter)
// so one client cannot guess another's session.

#include <string>

#include "core/common/result.h"

namespace psoloc {

inline constexpr size_t kSessionIdLength = 32;

std::string make_session_id();  // from std::random_device
// "session id 'xyz' is malformed: expected 32 lowercase hex digits".
Status validate_session_id(const std::string& id);

}  // namespace psoloc
