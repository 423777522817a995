#pragma once

// SessionSnapshot -> v1::SessionInfo (GetSession, ListSessions, CreateSession,
// CloseSession).

#include "psoloc/v1/session_service.pb.h"
#include "server/session/session_snapshot.h"

namespace psoloc {

v1::SessionCounters to_proto(const SessionCounters& counters);
v1::SessionInfo to_proto(const SessionSnapshot& snapshot);

}  // namespace psoloc
