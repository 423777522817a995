#include "psoloc/client/client.h"

#include <grpcpp/grpcpp.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "client/src/connection.h"
#include "client/src/proto_convert.h"
#include "client/src/session_impl.h"
#include "psoloc/v1/map_service.grpc.pb.h"
#include "psoloc/v1/session_service.grpc.pb.h"

namespace psoloc::client {

std::unique_ptr<grpc::ClientContext> make_context(const Connection& connection, CallKind kind) {
  auto context = std::make_unique<grpc::ClientContext>();
  if (!connection.bearer_token.empty()) {
    context->AddMetadata("authorization", "Bearer " + connection.bearer_token);
  }
  if (kind != CallKind::kStream) {
    context->set_deadline(std::chrono::system_clock::now() + connection.call_deadline);
  }
  if (kind == CallKind::kUnary) context->set_wait_for_ready(true);
  return context;
}

Status unary_status(const Connection& connection, const grpc::Status& status) {
  if (status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED &&
      connection.channel->GetState(false) != GRPC_CHANNEL_READY) {
    return make_status(StatusCode::kDeadlineExceeded,
                       "no server ready at " + connection.address + " within the " +
                           std::to_string(connection.call_deadline.count()) +
                           " ms deadline (is it running, on this port, with this TLS setting?)");
  }
  return from_grpc(status);
}

class Client::Impl {
 public:
  Impl(ClientOptions options, std::shared_ptr<const Connection> connection)
      : options_(std::move(options)),
        connection_(std::move(connection)),
        maps_(v1::MapService::NewStub(connection_->channel)),
        sessions_(v1::SessionService::NewStub(connection_->channel)) {}

  // One unary call: fresh context with token and deadline, status converted.
  template <typename Stub, typename Request, typename Response>
  Status call(Stub* stub,
              grpc::Status (Stub::*method)(grpc::ClientContext*, const Request&, Response*),
              const Request& request, Response* response) {
    std::unique_ptr<grpc::ClientContext> context = make_context(*connection_, CallKind::kUnary);
    return unary_status(*connection_, (stub->*method)(context.get(), request, response));
  }

  ClientOptions options_;
  std::shared_ptr<const Connection> connection_;
  std::unique_ptr<v1::MapService::Stub> maps_;
  std::unique_ptr<v1::SessionService::Stub> sessions_;
};

StatusOr<std::unique_ptr<Client>> Client::create(const ClientOptions& options) {
  if (options.address.empty()) {
    return make_status(StatusCode::kInvalidArgument, "client.address is empty");
  }
  if (options.call_deadline.count() <= 0) {
    return make_status(StatusCode::kInvalidArgument,
                       "client.call_deadline is " + std::to_string(options.call_deadline.count()) +
                           " ms, must be > 0");
  }
  if (Status s = validate(options.reconnect); !s.ok()) return s;
  if (options.bearer_token.find_first_of("\r\n") != std::string::npos) {
    return make_status(StatusCode::kInvalidArgument, "client.bearer_token contains a line break");
  }

  std::shared_ptr<grpc::ChannelCredentials> credentials;
  if (options.tls_root_cert_pem.has_value()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *options.tls_root_cert_pem;
    credentials = grpc::SslCredentials(ssl);
  } else {
    credentials = grpc::InsecureChannelCredentials();
  }
  // The channel's own reconnect backoff follows the session policy, so a restarted
  // server is reachable again as soon as the session retries (gRPC's default caps
  // at 120 s).
  grpc::ChannelArguments args;
  const auto to_int = [](std::chrono::milliseconds ms) {
    return static_cast<int>(std::min<int64_t>(ms.count(), INT32_MAX));
  };
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS,
              std::max(1, to_int(options.reconnect.initial_delay)));
  // GRPC_ARG_MIN_RECONNECT_BACKOFF_MS is also the floor of every connection attempt's
  // timeout: set to the 100 ms initial delay, each attempt on a restarted server that
  // took longer to handshake was cut off ("tcp handshaker shutdown") and the SDK found
  // the server only seconds later. A connection gets the call deadline instead.
  args.SetInt(GRPC_ARG_MIN_RECONNECT_BACKOFF_MS, std::max(1, to_int(options.call_deadline)));
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, std::max(1, to_int(options.reconnect.max_delay)));
  auto connection = std::make_shared<Connection>();
  connection->channel = grpc::CreateCustomChannel(options.address, credentials, args);
  connection->bearer_token = options.bearer_token;
  connection->address = options.address;
  connection->call_deadline = options.call_deadline;
  return std::unique_ptr<Client>(
      new Client(std::make_unique<Impl>(options, std::move(connection))));
}

Client::Client(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Client::~Client() = default;

const ClientOptions& Client::options() const { return impl_->options_; }

namespace {

// A file's bytes; NOT_FOUND naming it and what it was expected to be.
StatusOr<std::string> read_map_file(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return make_status(StatusCode::kNotFound,
                       path.string() + ": cannot open (expected " + what + ")");
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

StatusOr<PutMapResult> Client::put_map_file(const std::string& name, const std::string& path) {
  StatusOr<std::string> yaml = read_map_file(path, "a wall-map YAML or a ROS map_server YAML");
  if (!yaml.ok()) return yaml.status();
  v1::PutMapFileRequest request;
  request.set_name(name);
  request.mutable_yaml()->set_path(path);
  request.mutable_yaml()->set_content(std::move(*yaml));
  // The server parses; a map_server YAML's image is asked for by the YAML's own
  // `image:` value, so the SDK never reads YAML itself. Two rounds at most.
  for (int round = 0; round < 2; ++round) {
    v1::PutMapFileResponse response;
    if (Status s =
            impl_->call(impl_->maps_.get(), &v1::MapService::Stub::PutMapFile, request, &response);
        !s.ok()) {
      return s;
    }
    if (response.needs_images().empty()) {
      return PutMapResult{from_proto(response.info()), response.replaced()};
    }
    if (round > 0) break;
    const std::filesystem::path base = std::filesystem::path(path).parent_path();
    for (const std::string& image : response.needs_images()) {
      const std::filesystem::path file =
          std::filesystem::path(image).is_absolute() ? std::filesystem::path(image) : base / image;
      StatusOr<std::string> bytes =
          read_map_file(file, "the PGM or PNG image " + path + " names in 'image: " + image + "'");
      if (!bytes.ok()) return bytes.status();
      v1::MapFile* sent = request.add_images();
      sent->set_path(image);
      sent->set_content(std::move(*bytes));
    }
  }
  return make_status(StatusCode::kInternal,
                     path + ": the server asked for the image again after it was sent");
}

StatusOr<PutMapResult> Client::put_map(const Map& map) {
  v1::PutMapRequest request;
  to_proto(map, request.mutable_map());
  v1::PutMapResponse response;
  if (Status s = impl_->call(impl_->maps_.get(), &v1::MapService::Stub::PutMap, request, &response);
      !s.ok()) {
    return s;
  }
  return PutMapResult{from_proto(response.info()), response.replaced()};
}

StatusOr<Map> Client::get_map(const std::string& name) {
  v1::GetMapRequest request;
  request.set_name(name);
  v1::GetMapResponse response;
  if (Status s = impl_->call(impl_->maps_.get(), &v1::MapService::Stub::GetMap, request, &response);
      !s.ok()) {
    return s;
  }
  return from_proto(response.map());
}

StatusOr<std::vector<MapInfo>> Client::list_maps() {
  v1::ListMapsResponse response;
  if (Status s = impl_->call(impl_->maps_.get(), &v1::MapService::Stub::ListMaps,
                             v1::ListMapsRequest(), &response);
      !s.ok()) {
    return s;
  }
  std::vector<MapInfo> maps;
  for (const v1::MapInfo& info : response.maps()) maps.push_back(from_proto(info));
  return maps;
}

Status Client::delete_map(const std::string& name) {
  v1::DeleteMapRequest request;
  request.set_name(name);
  v1::DeleteMapResponse response;
  return impl_->call(impl_->maps_.get(), &v1::MapService::Stub::DeleteMap, request, &response);
}

StatusOr<SessionInfo> Client::create_session(const std::string& map_name,
                                             const SessionConfig& config) {
  v1::CreateSessionRequest request;
  request.set_map_name(map_name);
  to_proto(config, request.mutable_config());
  v1::CreateSessionResponse response;
  if (Status s = impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::CreateSession,
                             request, &response);
      !s.ok()) {
    return s;
  }
  return from_proto(response.session());
}

StatusOr<SessionInfo> Client::get_session(const std::string& id) {
  v1::GetSessionRequest request;
  request.set_id(id);
  v1::GetSessionResponse response;
  if (Status s = impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::GetSession, request,
                             &response);
      !s.ok()) {
    return s;
  }
  return from_proto(response.session());
}

StatusOr<std::vector<SessionInfo>> Client::list_sessions() {
  v1::ListSessionsResponse response;
  if (Status s = impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::ListSessions,
                             v1::ListSessionsRequest(), &response);
      !s.ok()) {
    return s;
  }
  std::vector<SessionInfo> sessions;
  for (const v1::SessionInfo& info : response.sessions()) sessions.push_back(from_proto(info));
  return sessions;
}

StatusOr<SessionInfo> Client::close_session(const std::string& id) {
  v1::CloseSessionRequest request;
  request.set_id(id);
  v1::CloseSessionResponse response;
  if (Status s = impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::CloseSession,
                             request, &response);
      !s.ok()) {
    return s;
  }
  return from_proto(response.session());
}

Status Client::set_pose_hint(const std::string& id, const Pose2& pose,
                             const PoseCovariance& covariance) {
  v1::SetPoseHintRequest request;
  request.set_session_id(id);
  request.mutable_pose()->set_x(pose.x);
  request.mutable_pose()->set_y(pose.y);
  request.mutable_pose()->set_theta(pose.theta);
  for (const double c : covariance) request.add_covariance(c);
  v1::SetPoseHintResponse response;
  return impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::SetPoseHint, request,
                     &response);
}

Status Client::relocalize(const std::string& id) {
  v1::RelocalizeRequest request;
  request.set_session_id(id);
  v1::RelocalizeResponse response;
  return impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::Relocalize, request,
                     &response);
}

StatusOr<LocalizeOnceResult> Client::localize_once(const std::string& map_name,
                                                   const SessionConfig& config, const Scan& first,
                                                   const Scan& second,
                                                   const OdometryDelta& odometry) {
  if (Status s = validate(first); !s.ok()) return s;
  if (Status s = validate(second); !s.ok()) return s;
  if (Status s = validate(odometry); !s.ok()) return s;
  v1::LocalizeOnceRequest request;
  request.set_map_name(map_name);
  to_proto(config, request.mutable_config());
  to_proto(first, request.mutable_first());
  to_proto(second, request.mutable_second());
  to_proto(odometry, request.mutable_odometry());
  v1::LocalizeOnceResponse response;
  if (Status s = impl_->call(impl_->sessions_.get(), &v1::SessionService::Stub::LocalizeOnce,
                             request, &response);
      !s.ok()) {
    return s;
  }
  return from_proto(response);
}

StatusOr<std::unique_ptr<Session>> Client::attach_session(const std::string& id,
                                                          SessionOptions options) {
  if (id.empty()) return make_status(StatusCode::kInvalidArgument, "session id is empty");
  if (Status s = validate(options.backoff); !s.ok()) return s;
  auto impl = std::make_shared<Session::Impl>(impl_->connection_, id, std::move(options));
  impl->start();
  return std::make_unique<Session>(std::move(impl));
}

StatusOr<std::unique_ptr<Session>> Client::start_session(const std::string& map_name,
                                                         const SessionConfig& config,
                                                         SessionOptions options) {
  StatusOr<SessionInfo> info = create_session(map_name, config);
  if (!info.ok()) return info.status();
  return attach_session(info->id, std::move(options));
}

}  // namespace psoloc::client
