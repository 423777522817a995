#pragma once

// A gRPC server interceptor counting every finished call by method and status code
// (psoloc_rpcs_total), so the handlers need not know about metrics.

#include <memory>

#include <grpcpp/support/server_interceptor.h>

namespace psoloc {

class ServerMetrics;

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
make_rpc_metrics_interceptor_factory(ServerMetrics& metrics);

// "OK", "INVALID_ARGUMENT", ... as grpc_status_code names them.
const char* status_code_name(grpc::StatusCode code);

}  // namespace psoloc
