#pragma once

// Runs a unary handler's body on the worker pool and finishes the call with the
// returned status, so no compute or file I/O happens on a gRPC thread. An escaped
// exception becomes INTERNAL, never a crash.

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/post.hpp>
#include <exception>
#include <string>
#include <utility>

#include <grpcpp/grpcpp.h>
#include <spdlog/spdlog.h>

namespace psoloc {

template <typename Body>
grpc::ServerUnaryReactor* run_unary(const boost::asio::any_io_executor& pool,
                                    grpc::CallbackServerContext* context, Body body) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  boost::asio::post(pool, [reactor, body = std::move(body)]() mutable {
    grpc::Status status;
    try {
      status = body();
    } catch (const std::exception& e) {
      spdlog::error("handler failed: {}", e.what());
      status = grpc::Status(grpc::StatusCode::INTERNAL, std::string("internal error: ") + e.what());
    }
    reactor->Finish(status);
  });
  return reactor;
}

inline grpc::ServerUnaryReactor* finish_now(grpc::CallbackServerContext* context,
                                            const grpc::Status& status) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  reactor->Finish(status);
  return reactor;
}

inline grpc::Status invalid_argument(const std::string& message) {
  return {grpc::StatusCode::INVALID_ARGUMENT, message};
}

}  // namespace psoloc
