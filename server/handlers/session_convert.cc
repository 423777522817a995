#include "server/handlers/session_convert.h"

#include "wire/config_convert.h"
#include "wire/estimate_convert.h"
#include "wire/pose_convert.h"

namespace psoloc {

v1::SessionCounters to_proto(const SessionCounters& counters) {
  v1::SessionCounters out;
  out.set_scans(counters.scans);
  out.set_answered(counters.answered);
  out.set_dropped(counters.dropped);
  out.set_repeats(counters.repeats);
  out.set_unverified(counters.unverified);
  out.set_localized(counters.localized);
  out.set_compute_ms(counters.compute_ms);
  out.set_rejected(counters.rejected);
  return out;
}

v1::SessionInfo to_proto(const SessionSnapshot& snapshot) {
  v1::SessionInfo out;
  out.set_id(snapshot.id);
  out.set_map_name(snapshot.map_name);
  *out.mutable_config() = to_proto(snapshot.config);
  out.set_state(snapshot.streaming ? v1::SESSION_STREAMING : v1::SESSION_OPEN);
  *out.mutable_counters() = to_proto(snapshot.counters);
  out.set_idle_seconds(snapshot.idle_seconds);
  out.set_last_status(snapshot.last_status.has_value() ? to_proto(*snapshot.last_status)
                                                       : v1::STATUS_UNSPECIFIED);
  if (snapshot.last_pose.has_value()) *out.mutable_last_pose() = to_proto(*snapshot.last_pose);
  return out;
}

}  // namespace psoloc
