#pragma once

// Stores a map for PutMap and PutMapFile alike: name, limits and content checked,
// written durably, the prepared-map cache purged on a replace. On the worker pool.

#include <grpcpp/grpcpp.h>

#include "psoloc/v1/map_service.pb.h"
#include "server/service/service_context.h"

namespace psoloc {

// INVALID_ARGUMENT / RESOURCE_EXHAUSTED naming the field, INTERNAL on a storage failure.
grpc::Status store_map(ServiceContext& ctx, const v1::Map& map, v1::MapInfo* info, bool* replaced);

}  // namespace psoloc
