// The Localize stream: the robot streams scans, the session answers with estimates.
//
// Per-stream state lives here and is released when the call ends. The first message
// must name the session; a session takes one stream at a time, so a second
// concurrent attach fails with FAILED_PRECONDITION and the first keeps running. (We
// refuse rather than replace so a stray client cannot steal a robot's session; a
// dead stream is detected by gRPC keepalive and then detaches by itself.) Only such
// protocol misuse ends a stream: a bad scan is answered with STATUS_REJECTED and the
// stream goes on (convert()). A write that fails means the client is gone. No gRPC op
// is started while a mutex is held.

#include <mutex>
#include <optional>

#include <spdlog/spdlog.h>

#include "rules/scan_rules.h"
#include "server/handlers/handlers.h"
#include "server/handlers/limits.h"
#include "server/session/session_id.h"
#include "wire/estimate_convert.h"
#include "wire/pose_convert.h"
#include "wire/scan_convert.h"

namespace psoloc {

namespace {

class LocalizeReactor final : public LocalizeStreamReactor,
                              public EstimateSink,
                              public std::enable_shared_from_this<LocalizeReactor> {
 public:
  explicit LocalizeReactor(ServiceContext& ctx) : ctx_(ctx) {}

  void start() {
    self_ = shared_from_this();  // released at OnDone, like `delete this`
    if (!ctx_.streams.add(shared_from_this())) {
      finish({grpc::StatusCode::UNAVAILABLE, "server is shutting down"});
      return;
    }
    StartRead(&request_);
  }

  void OnReadDone(bool ok) override {
    if (!ok) {  // the client half-closed: answer what is in flight, then end with OK
      std::shared_ptr<Session> session = attached_session();
      if (session == nullptr) {
        finish(grpc::Status::OK);
        return;
      }
      session->when_idle([self = shared_from_this()] { self->finish(grpc::Status::OK); });
      return;
    }
    if (grpc::Status s = accept(request_); !s.ok()) {
      finish(s);
      return;
    }
    StartRead(&request_);
  }

  bool deliver(const Estimate& estimate) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (finish_requested_) return false;
      response_ =
          to_proto(estimate.result, estimate.sequence, estimate.timestamp_s, estimate.dropped);
      write_in_flight_ = true;
    }
    StartWrite(&response_);
    return true;
  }

  void OnWriteDone(bool ok) override {
    std::optional<grpc::Status> deferred;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      write_in_flight_ = false;
      if (finish_requested_ && !finish_sent_) {
        finish_sent_ = true;
        deferred = finish_status_;
      }
    }
    if (deferred.has_value()) Finish(*deferred);
    if (std::shared_ptr<Session> session = attached_session()) session->delivered(ok);
    if (!ok) finish({grpc::StatusCode::CANCELLED, "the client is gone (write failed)"});
  }

  // Idempotent; waits for a write in flight to complete first. The session is
  // detached before the client can see the status, so it may re-attach at once.
  void finish(const grpc::Status& status) override {
    std::shared_ptr<Session> session;
    bool finish_now = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (finish_requested_) return;
      finish_requested_ = true;
      finish_status_ = status;
      session = session_;
      finish_now = !write_in_flight_;  // else OnWriteDone finishes
      finish_sent_ = finish_now;
    }
    if (session != nullptr) session->detach(this);
    if (finish_now) Finish(status);
  }

  void OnCancel() override { finish({grpc::StatusCode::CANCELLED, "the call was cancelled"}); }

  void OnDone() override {
    if (std::shared_ptr<Session> session = attached_session()) session->detach(this);
    spdlog::debug("session={} event=stream_done scans={}", session_id_, scans_);
    ctx_.streams.remove(this);
    std::shared_ptr<LocalizeReactor> last =
        std::move(self_);  // may destroy *this: touch nothing after
  }

 private:
  std::shared_ptr<Session> attached_session() {
    std::lock_guard<std::mutex> lock(mutex_);
    return session_;
  }

  grpc::Status accept(const v1::LocalizeRequest& request) {
    std::shared_ptr<Session> attached = attached_session();
    if (attached == nullptr) {
      if (Status s = validate_session_id(request.session_id()); !s.ok()) {
        return {grpc::StatusCode::INVALID_ARGUMENT,
                "the first LocalizeRequest must name the session: " + s.error()};
      }
      std::shared_ptr<Session> session = ctx_.sessions.get(request.session_id());
      if (session == nullptr) {
        return {grpc::StatusCode::NOT_FOUND, "no session " + request.session_id()};
      }
      if (grpc::Status s = session->attach(shared_from_this()); !s.ok()) return s;
      session_id_ = session->id();
      std::lock_guard<std::mutex> lock(mutex_);
      session_ = std::move(session);
    } else if (!request.session_id().empty() && request.session_id() != session_id_) {
      return {grpc::StatusCode::INVALID_ARGUMENT,
              "session_id changed within the stream (attached to " + session_id_ + ")"};
    }
    ++scans_;
    spdlog::debug("session={} event=scan seq={}", session_id_, request.sequence());
    attached_session()->submit(convert(request));
    return grpc::Status::OK;
  }

  // A scan that breaks the scan rules (rules/scan_rules.h, in the order the SDK checks
  // them) or the server's size limits is refused on its own: the session answers it
  // with kRejected and the stream goes on. Its odometry, when valid, still counts.
  ScanRequest convert(const v1::LocalizeRequest& request) const {
    ScanRequest out;
    out.sequence = request.sequence();
    out.timestamp_s = request.timestamp();
    Result<Pose2> delta = from_proto(request.odometry(), "odometry");
    if (delta.ok()) out.odometry_delta = *delta;
    if (scan_rules::Refusal r = scan_rules::check_timestamp(request.timestamp())) {
      out.rejection = std::move(*r);
    } else if (grpc::Status s = check_scan_limits(request.scan(), ctx_.limits, "scan"); !s.ok()) {
      out.rejection = s.error_message();
    } else if (Result<Scan> scan = from_proto(request.scan(), request.timestamp()); !scan.ok()) {
      out.rejection = scan.error();
    } else if (!delta.ok()) {
      out.rejection = delta.error();
    } else {
      out.scan = std::move(scan).value();
    }
    return out;
  }

  ServiceContext& ctx_;
  std::shared_ptr<LocalizeReactor> self_;
  v1::LocalizeRequest request_;  // touched only by the read chain
  std::string session_id_;       // read chain only
  uint64_t scans_ = 0;

  std::mutex mutex_;                  // guards the session and the write / finish state below
  std::shared_ptr<Session> session_;  // set by the first read
  v1::PoseEstimate response_;
  bool write_in_flight_ = false;
  bool finish_requested_ = false;
  bool finish_sent_ = false;
  grpc::Status finish_status_;
};

class RejectedStream final : public LocalizeStreamReactor {
 public:
  explicit RejectedStream(const grpc::Status& status) { Finish(status); }
  void OnDone() override { delete this; }
};

}  // namespace

LocalizeStreamReactor* handle_localize(ServiceContext& ctx, grpc::CallbackServerContext* /*call*/) {
  auto reactor = std::make_shared<LocalizeReactor>(ctx);
  reactor->start();  // keeps itself alive until OnDone
  return reactor.get();
}

LocalizeStreamReactor* reject_stream(const grpc::Status& status) {
  return new RejectedStream(status);
}

}  // namespace psoloc
