#pragma once

// Limit checks on requests, before they are converted (and allocated) in full.

#include <grpcpp/support/status.h>

#include "core/localize/localizer_config.h"
#include "psoloc/v1/map_service.pb.h"
#include "psoloc/v1/session_service.pb.h"
#include "server/server_options.h"

namespace psoloc {

grpc::Status check_map_limits(const v1::Map& map, const ServerLimits& limits);
grpc::Status check_scan_limits(const v1::Scan& scan, const ServerLimits& limits,
                               const std::string& path);
// After conversion (a config is small): the compute a session may ask for.
grpc::Status check_config_limits(const LocalizerConfig& config, const ServerLimits& limits);

}  // namespace psoloc
