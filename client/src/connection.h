#pragma once

// Connection: the channel and call settings a Client shares with its Sessions. Internal.

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>

#include <chrono>
#include <memory>
#include <string>

namespace psoloc::client {

struct Connection {
  std::shared_ptr<grpc::Channel> channel;
  std::string bearer_token;                    // empty: no authorization header
  std::chrono::milliseconds call_deadline{0};  // unary calls
};

// A context carrying the bearer token; with_deadline sets the per-call deadline
// (unary calls), streams have none.
std::unique_ptr<grpc::ClientContext> make_context(const Connection& connection, bool with_deadline);

}  // namespace psoloc::client
