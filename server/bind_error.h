#pragma once

// Why psoloc-server could not listen: gRPC's BuildAndStart only says it failed, so
// the address is bound once more with a plain socket to learn the system's reason
// ("Address already in use", "Cannot assign requested address", "Permission denied").

#include <string>

#include "core/common/host_port.h"

namespace psoloc {

// "address already in use" style text for `address`, or "" when it binds now.
std::string bind_failure_reason(const HostPort& address);

}  // namespace psoloc
