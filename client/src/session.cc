#include "psoloc/client/session.h"

#include <grpcpp/grpcpp.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <utility>

#include "client/src/connection.h"
#include "client/src/proto_convert.h"
#include "client/src/session_impl.h"
#include "psoloc/client/se2.h"
#include "psoloc/v1/session_service.grpc.pb.h"

namespace psoloc::client {
namespace {

// How long close() may wait for a manager thread that is waiting out a backoff.
constexpr std::chrono::milliseconds kCloseCheckInterval{50};
// How long a half-closed stream may take to end on the server's OK. An idle stream
// ends in one round trip; a longer wait means a wedged network, and the stream is
// cancelled instead.
constexpr std::chrono::milliseconds kGracefulCloseTimeout{500};

// Errors after which re-attaching can help. NOT_FOUND (session gone),
// INVALID_ARGUMENT, UNAUTHENTICATED, PERMISSION_DENIED, ... are final.
// FAILED_PRECONDITION is retried (bounded by the backoff): a server answers it while
// the broken stream is still attached on its side. OK counts as
// retryable: a server that ends the stream cleanly (shutdown) may come back, and a
// closed session then fails the re-attach with NOT_FOUND.
bool is_retryable(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
    case StatusCode::kCancelled:
    case StatusCode::kUnknown:
    case StatusCode::kDeadlineExceeded:
    case StatusCode::kAborted:
    case StatusCode::kInternal:
    case StatusCode::kUnavailable:
    case StatusCode::kResourceExhausted:
    case StatusCode::kFailedPrecondition:  // the old stream is still attached server-side
      return true;
    default:
      return false;
  }
}

}  // namespace

Session::Impl::Impl(std::shared_ptr<const Connection> connection, std::string id,
                    SessionOptions options)
    : connection_(std::move(connection)),
      stub_(v1::SessionService::NewStub(connection_->channel)),
      id_(std::move(id)),
      options_(std::move(options)) {
  if (options_.max_queued_scans == 0) options_.max_queued_scans = 1;
  if (options_.max_queued_poses == 0) options_.max_queued_poses = 1;
}

Session::Impl::~Impl() { close(); }

void Session::Impl::start() {
  manager_ = std::thread([this] { run(); });
}

StatusOr<uint64_t> Session::Impl::send(const Scan& scan, const OdometryDelta& odometry) {
  // The server's rules and order (rules/scan_rules.h): the scan, then the odometry.
  const Status odometry_valid = validate(odometry);
  if (Status s = validate(scan); !s.ok()) {
    // Not sent, but the robot did move: the next scan carries this motion, as the
    // server carries a rejected scan's.
    if (odometry_valid.ok()) {
      std::lock_guard lock(mu_);
      unsent_odometry_ = compose(unsent_odometry_, odometry);
      odometry_pose_ = compose(odometry_pose_, to_pose(odometry));
    }
    return s;
  }
  if (!odometry_valid.ok()) return odometry_valid;
  Outbound item;
  item.timestamp_s = scan.timestamp_s;
  to_proto(scan, &item.scan);  // converted here, off the network thread's critical path
  std::lock_guard lock(mu_);
  item.odometry = compose(unsent_odometry_, odometry);
  unsent_odometry_ = {};
  if (state_ == SessionState::kFailed) return failure_;
  if (closing_)
    return make_status(StatusCode::kFailedPrecondition, "session " + id_ + " is closed");
  item.sequence = next_sequence_++;
  const uint64_t sequence = item.sequence;
  odometry_pose_ = compose(odometry_pose_, to_pose(odometry));
  last_timestamp_s_ = scan.timestamp_s;
  correction_.remember(sequence, odometry_pose_);
  pending_.push_back(std::move(item));
  // While reconnecting keep only the newest scan; while connected bound the queue.
  const size_t limit = state_ == SessionState::kReconnecting ? 1 : options_.max_queued_scans;
  while (pending_.size() > limit) coalesce_oldest_locked();
  cv_.notify_all();
  return sequence;
}

void Session::Impl::coalesce_oldest_locked() {
  // The oldest scan is never sent: the next one carries its motion as well.
  Outbound& next = pending_[1];
  next.odometry = compose(pending_.front().odometry, next.odometry);
  pending_.pop_front();
  ++stats_.coalesced;
}

StatusOr<PoseEstimate> Session::Impl::next_pose(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  const bool ready = pose_cv_.wait_for(lock, timeout, [&] {
    return !poses_.empty() || state_ == SessionState::kFailed || stopped_;
  });
  if (!poses_.empty()) {
    PoseEstimate estimate = std::move(poses_.front());
    poses_.pop_front();
    return estimate;
  }
  if (state_ == SessionState::kFailed) return failure_;
  if (stopped_)
    return make_status(StatusCode::kFailedPrecondition, "session " + id_ + " is closed");
  (void)ready;
  return make_status(StatusCode::kDeadlineExceeded,
                     "no estimate within " + std::to_string(timeout.count()) + " ms");
}

Status Session::Impl::drain(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  pose_cv_.wait_for(lock, timeout, [&] {
    return (pending_.empty() && resend_.empty() && in_flight_.empty()) ||
           state_ == SessionState::kFailed || stopped_;
  });
  if (state_ == SessionState::kFailed) return failure_;
  if (pending_.empty() && resend_.empty() && in_flight_.empty()) return Status::Ok();
  if (stopped_)
    return make_status(StatusCode::kFailedPrecondition, "session " + id_ + " is closed");
  return make_status(StatusCode::kDeadlineExceeded,
                     std::to_string(pending_.size() + resend_.size() + in_flight_.size()) +
                         " scans still unanswered after " + std::to_string(timeout.count()) +
                         " ms");
}

SessionState Session::Impl::state() const {
  std::lock_guard lock(mu_);
  return state_;
}

Status Session::Impl::failure() const {
  std::lock_guard lock(mu_);
  return failure_;
}

SessionStats Session::Impl::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

void Session::Impl::close() {
  const bool on_manager = manager_.get_id() == std::this_thread::get_id();
  {
    std::unique_lock lock(mu_);
    closing_ = true;
    cv_.notify_all();
    // The manager half-closes an idle stream (stream_once); a manager blocked in a
    // write or a half-close that does not end in time is cancelled from here.
    const bool stopped =
        on_manager || !manager_.joinable() ||
        pose_cv_.wait_for(lock, 2 * kGracefulCloseTimeout, [&] { return stopped_; });
    if (!stopped && active_context_ != nullptr) active_context_->TryCancel();
  }
  if (manager_.joinable() && !on_manager) manager_.join();
}

void Session::Impl::break_stream() {
  std::lock_guard lock(mu_);
  if (active_context_ != nullptr) active_context_->TryCancel();
}

void Session::Impl::set_state_locked(SessionState state, const Status& why,
                                     std::vector<StateChange>* changes) {
  if (state_ == state) return;
  state_ = state;
  changes->push_back({state, why});
  pose_cv_.notify_all();
}

void Session::Impl::notify(std::vector<StateChange>* changes) {
  if (options_.on_state) {
    for (const StateChange& change : *changes) options_.on_state(change.state, change.why);
  }
  changes->clear();
}

void Session::Impl::read_loop(Stream* stream) {
  v1::PoseEstimate message;
  while (stream->Read(&message)) {
    PoseEstimate estimate = from_proto(message);
    // The callback runs first, so next_pose() never hands out an estimate whose
    // callback has not run yet.
    if (options_.on_pose) options_.on_pose(estimate);
    {
      std::lock_guard lock(mu_);
      // Answers come in order; older unanswered scans were coalesced by the server.
      while (!in_flight_.empty() && in_flight_.front().sequence <= estimate.sequence) {
        in_flight_.pop_front();
      }
      answered_on_stream_ = true;
      ++stats_.answered;
      correction_.on_estimate(estimate);
      poses_.push_back(std::move(estimate));
      while (poses_.size() > options_.max_queued_poses) poses_.pop_front();
    }
    pose_cv_.notify_all();
  }
  std::lock_guard lock(mu_);
  stream_ended_ = true;
  cv_.notify_all();
}

StatusOr<uint64_t> Session::Impl::fetch_received_scans() {
  v1::GetSessionRequest request;
  request.set_id(id_);
  v1::GetSessionResponse response;
  std::unique_ptr<grpc::ClientContext> context =
      make_context(*connection_, CallKind::kSessionProbe);
  if (Status s = from_grpc(stub_->GetSession(context.get(), request, &response)); !s.ok()) {
    return s;
  }
  return response.session().counters().scans();
}

Status Session::Impl::prepare_locked(std::unique_lock<std::mutex>& lock) {
  // Asked before every stream, not only when scans await a re-send: the server learns
  // a stream's session only from its first message, so an idle re-attached stream
  // would never hear that the session is gone (NOT_FOUND after a server restart).
  lock.unlock();
  StatusOr<uint64_t> received = fetch_received_scans();
  lock.lock();
  if (!received.ok()) return received.status();
  if (need_baseline_) {
    expected_received_ = *received;
    need_baseline_ = false;
  }
  // The server received a prefix of what was written (one ordered stream). Scans it
  // has were processed, their estimates lost (the server counts those in the next
  // estimate's `dropped`); the rest go again, so no motion is lost or applied twice.
  const uint64_t missing = expected_received_ > *received ? expected_received_ - *received : 0;
  while (resend_.size() > missing) resend_.pop_front();
  expected_received_ -= resend_.size();
  return Status::Ok();
}

Status Session::Impl::stream_once(std::unique_lock<std::mutex>& lock,
                                  std::vector<StateChange>* changes) {
  std::unique_ptr<grpc::ClientContext> context = make_context(*connection_, CallKind::kStream);
  active_context_ = context.get();
  stream_ended_ = false;
  if (opened_streams_++ > 0) ++stats_.reconnects;
  lock.unlock();
  std::unique_ptr<Stream> stream = stub_->Localize(context.get());
  std::thread reader([this, s = stream.get()] { read_loop(s); });
  lock.lock();
  if (closing_) context->TryCancel();

  bool named = false;  // the first message of a stream names the session
  while (true) {
    cv_.wait(lock,
             [&] { return closing_ || stream_ended_ || !resend_.empty() || !pending_.empty(); });
    if (closing_ || stream_ended_) break;
    const bool from_resend = !resend_.empty();
    std::deque<Outbound>& queue = from_resend ? resend_ : pending_;
    Outbound item = std::move(queue.front());
    queue.pop_front();
    lock.unlock();
    v1::LocalizeRequest request;
    if (!named) request.set_session_id(id_);
    const uint64_t sequence = item.sequence;
    request.set_sequence(sequence);
    request.set_timestamp(item.timestamp_s);
    *request.mutable_scan() = item.scan;
    to_proto(item.odometry, request.mutable_odometry());
    lock.lock();
    // In flight before the write: the estimate can arrive on the reader thread before
    // Write() returns here, and must find its scan to retire (else drain() waits on an
    // answered scan forever; psoloc_stream_log hung so once in 7 to 25 runs).
    in_flight_.push_back(std::move(item));
    lock.unlock();
    const bool written = stream->Write(request);
    lock.lock();
    if (!written) {
      // Not on the wire, so never answered: still the newest in flight. It goes first
      // on the next stream, odometry intact.
      if (!in_flight_.empty() && in_flight_.back().sequence == sequence) {
        queue.push_front(std::move(in_flight_.back()));
        in_flight_.pop_back();
      }
      break;
    }
    named = true;
    ++stats_.sent;
    ++expected_received_;
    if (from_resend) ++stats_.resent;
    set_state_locked(SessionState::kConnected, Status::Ok(), changes);
    lock.unlock();
    notify(changes);
    lock.lock();
  }
  if (closing_ && !stream_ended_ && in_flight_.empty()) {
    // Every scan answered: half-close, so the server ends the call with OK, a normal
    // end in its metrics and logs, where a cancellation would look like a fault.
    lock.unlock();
    stream->WritesDone();
    lock.lock();
    cv_.wait_for(lock, kGracefulCloseTimeout, [&] { return stream_ended_; });
  }
  if (closing_) context->TryCancel();
  lock.unlock();
  // A failed write means the call is over, so the reader's Read() returns too.
  reader.join();
  Status why = from_grpc(stream->Finish());
  lock.lock();
  active_context_ = nullptr;
  // Written but unanswered: prepare_locked() decides which of them the server lacks.
  while (!in_flight_.empty()) {
    resend_.push_front(std::move(in_flight_.back()));
    in_flight_.pop_back();
  }
  return why;
}

void Session::Impl::run() {
  std::vector<StateChange> changes;
  int failed_attempts = 0;
  std::unique_lock lock(mu_);
  while (!closing_) {
    answered_on_stream_ = false;
    // The session's backoff paces the retries, not the channel's own: without this a
    // retry found the channel in TRANSIENT_FAILURE, waiting out its separate backoff,
    // and failed at once (a restarted server was found only after ~9 s, robot_loop).
    if (opened_streams_ > 0)
      grpc::experimental::ChannelResetConnectionBackoff(connection_->channel.get());
    Status why = prepare_locked(lock);
    if (why.ok() && !closing_) why = stream_once(lock, &changes);
    if (closing_) break;
    if (answered_on_stream_) failed_attempts = 0;
    if (!is_retryable(why.code)) {
      failure_ = why;
      set_state_locked(SessionState::kFailed, why, &changes);
      break;
    }
    const BackoffPolicy& backoff = options_.backoff;
    if (backoff.max_attempts > 0 && failed_attempts >= backoff.max_attempts) {
      failure_ =
          make_status(StatusCode::kUnavailable,
                      "session " + id_ + ": gave up after " + std::to_string(failed_attempts) +
                          " reconnect attempts; last error: " + why.to_string());
      set_state_locked(SessionState::kFailed, failure_, &changes);
      break;
    }
    set_state_locked(SessionState::kReconnecting, why, &changes);
    while (pending_.size() > 1) coalesce_oldest_locked();
    const std::chrono::milliseconds delay = backoff_delay(backoff, failed_attempts);
    ++failed_attempts;
    lock.unlock();
    notify(&changes);
    wait_for_server(delay);
    lock.lock();
  }
  if (state_ != SessionState::kFailed) {
    set_state_locked(SessionState::kClosed, Status::Ok(), &changes);
  }
  stopped_ = true;
  pose_cv_.notify_all();
  lock.unlock();
  notify(&changes);
}

void Session::Impl::wait_for_server(std::chrono::milliseconds delay) {
  // The sync API polls a channel only inside a call: between calls a connection
  // attempt to a server that is back completes when gRPC's backup poller next runs,
  // every 5 s (measured: the SDK found a restarted server 4.4 s after it listened).
  // WaitForStateChange polls meanwhile, so the channel is READY as soon as the server
  // answers, and the retry goes at once instead of after the whole delay. Only a
  // channel that was not READY cuts the wait short: when the server is up and the
  // stream failed for another reason, the backoff is what protects the server.
  const auto until = std::chrono::system_clock::now() + delay;
  grpc::Channel& channel = *connection_->channel;
  grpc_connectivity_state state = channel.GetState(/*try_to_connect=*/true);
  bool ready_throughout = state == GRPC_CHANNEL_READY;
  while (ready_throughout || state != GRPC_CHANNEL_READY) {
    {
      std::lock_guard lock(mu_);
      if (closing_) return;
    }
    const auto now = std::chrono::system_clock::now();
    if (now >= until) return;
    // close() cannot interrupt WaitForStateChange: it looks at closing_ this often.
    channel.WaitForStateChange(state, std::min(until, now + kCloseCheckInterval));
    state = channel.GetState(/*try_to_connect=*/true);
    if (state != GRPC_CHANNEL_READY) ready_throughout = false;
  }
}

void Session::Impl::forget_pose() {
  std::lock_guard lock(mu_);
  correction_.forget(next_sequence_ - 1);
}

Status Session::Impl::set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) {
  v1::SetPoseHintRequest request;
  request.set_session_id(id_);
  request.mutable_pose()->set_x(pose.x);
  request.mutable_pose()->set_y(pose.y);
  request.mutable_pose()->set_theta(pose.theta);
  for (const double c : covariance) request.add_covariance(c);
  v1::SetPoseHintResponse response;
  std::unique_ptr<grpc::ClientContext> context = make_context(*connection_, CallKind::kUnary);
  Status s = unary_status(*connection_, stub_->SetPoseHint(context.get(), request, &response));
  if (s.ok()) forget_pose();
  return s;
}

Status Session::Impl::relocalize() {
  v1::RelocalizeRequest request;
  request.set_session_id(id_);
  v1::RelocalizeResponse response;
  std::unique_ptr<grpc::ClientContext> context = make_context(*connection_, CallKind::kUnary);
  Status s = unary_status(*connection_, stub_->Relocalize(context.get(), request, &response));
  if (s.ok()) forget_pose();
  return s;
}

Session::Session(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
Session::~Session() { close(); }
const std::string& Session::id() const { return impl_->id(); }
StatusOr<uint64_t> Session::send(const Scan& scan, const OdometryDelta& odometry) {
  return impl_->send(scan, odometry);
}

std::optional<PoseNow> Session::Impl::pose_at(const OdometryDelta& since_last_send) const {
  std::lock_guard lock(mu_);
  const std::optional<Correction>& correction = correction_.current();
  if (!correction) return std::nullopt;
  PoseNow now;
  now.pose = *correction_.map_pose(compose(odometry_pose_, to_pose(since_last_send)));
  now.verified_sequence = correction->sequence;
  now.verified_timestamp_s = correction->verified_stamp_s;
  now.age_s = last_timestamp_s_ - correction->verified_stamp_s;
  return now;
}

std::optional<PoseNow> Session::pose_at(const OdometryDelta& since_last_send) const {
  return impl_->pose_at(since_last_send);
}
StatusOr<PoseEstimate> Session::next_pose(std::chrono::milliseconds timeout) {
  return impl_->next_pose(timeout);
}
Status Session::drain(std::chrono::milliseconds timeout) { return impl_->drain(timeout); }
Status Session::set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) {
  return impl_->set_pose_hint(pose, covariance);
}
Status Session::relocalize() { return impl_->relocalize(); }
SessionState Session::state() const { return impl_->state(); }
Status Session::failure() const { return impl_->failure(); }
SessionStats Session::stats() const { return impl_->stats(); }
void Session::close() { impl_->close(); }
void Session::break_stream_for_testing() { impl_->break_stream(); }

}  // namespace psoloc::client
