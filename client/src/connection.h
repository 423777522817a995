#pragma once

// Connection: the channel and call settings a Client shares with its Sessions. Internal.

#include <grpcpp/channel.h>
#include <grpcpp/client_context.h>

#include <chrono>
#include <memory>
#include <string>

#include "psoloc/client/status.h"

namespace psoloc::client {

struct Connection {
  std::shared_ptr<grpc::Channel> channel;
  std::string bearer_token;                    // empty: no authorization header
  std::chrono::milliseconds call_deadline{0};  // unary calls
  std::string address;                         // as given, for errors
};

// How a call meets a server that is not up (yet).
enum class CallKind {
  // A user's unary call: per-call deadline and gRPC wait-for-ready, so a call made
  // before the server listens (a script that starts both) waits for it up to the
  // deadline instead of failing at once with UNAVAILABLE.
  kUnary,
  // A Session's own probe before each stream: the deadline, failing fast, so an
  // outage shows at once in Session::state() and the session's backoff paces retries.
  kSessionProbe,
  kStream,  // no deadline: a stream lives as long as the session
};

// A context carrying the bearer token and what `kind` asks for.
std::unique_ptr<grpc::ClientContext> make_context(const Connection& connection, CallKind kind);

// A unary call's status; a DEADLINE_EXCEEDED while the channel never got ready says
// so, naming the address and the deadline (the user's likely mistake: no server there).
Status unary_status(const Connection& connection, const grpc::Status& status);

}  // namespace psoloc::client
