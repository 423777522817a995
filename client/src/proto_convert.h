#pragma once

// SDK plain types <-> psoloc.v1 messages, and grpc::Status -> Status. Internal.

#include <grpcpp/support/status.h>

#include "psoloc/client/maps.h"
#include "psoloc/client/session_config.h"
#include "psoloc/client/session_info.h"
#include "psoloc/client/status.h"
#include "psoloc/client/types.h"
#include "psoloc/v1/map_service.pb.h"
#include "psoloc/v1/session_service.pb.h"

namespace psoloc::client {

void to_proto(const Scan& scan, v1::Scan* out);
void to_proto(const SessionConfig& config, v1::SessionConfig* out);
void to_proto(const OdometryDelta& delta, v1::OdometryDelta* out);
PoseEstimate from_proto(const v1::PoseEstimate& estimate);
SessionConfig from_proto(const v1::SessionConfig& config);
SessionInfo from_proto(const v1::SessionInfo& info);
LocalizeOnceResult from_proto(const v1::LocalizeOnceResponse& response);
void to_proto(const Map& map, v1::Map* out);
Map from_proto(const v1::Map& map);
MapInfo from_proto(const v1::MapInfo& info);

Status from_grpc(const grpc::Status& status);

// Client-side check of a scan (and its timestamp) and of the odometry before they are
// queued, with the server's own rules (rules/scan_rules.h), so a scan send() accepts is
// one the server accepts. Messages name the wire's fields, as the server's
// rejections do: "scan.lasers[1].angle_increment is 0, must be > 0 and <= ...".
Status validate(const Scan& scan);
Status validate(const OdometryDelta& delta);

}  // namespace psoloc::client
