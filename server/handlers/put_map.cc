#include "server/handlers/handlers.h"
#include "server/handlers/store_map.h"
#include "server/handlers/unary.h"

namespace psoloc {

grpc::ServerUnaryReactor* handle_put_map(ServiceContext& ctx, grpc::CallbackServerContext* call,
                                         const v1::PutMapRequest* request,
                                         v1::PutMapResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, request, response]() -> grpc::Status {
    bool replaced = false;
    grpc::Status s = store_map(ctx, request->map(), response->mutable_info(), &replaced);
    response->set_replaced(replaced);
    return s;
  });
}

}  // namespace psoloc
