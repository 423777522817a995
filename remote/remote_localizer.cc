#include "remote/remote_localizer.h"

#include <cmath>
#include <utility>

#include "remote/client_config.h"

namespace psoloc {

client::Scan to_client(const Scan& scan) {
  client::Scan out;
  out.timestamp_s = scan.timestamp_s;
  out.lasers.reserve(scan.lasers.size());
  for (const Laser& laser : scan.lasers) {
    client::Laser l;
    l.mount = {laser.mount.x, laser.mount.y, laser.mount.theta};
    l.angle_min_rad = laser.angle_min_rad;
    l.angle_increment_rad = laser.angle_increment_rad;
    l.range_min_m = laser.range_min_m;
    l.range_max_m = laser.range_max_m;
    l.ranges_m = laser.ranges_m;
    out.lasers.push_back(std::move(l));
  }
  return out;
}

namespace {

LocalizationStatus to_core(client::LocalizationStatus status) {
  switch (status) {
    case client::LocalizationStatus::kLocalized:
      return LocalizationStatus::kLocalized;
    case client::LocalizationStatus::kUnverified:
      return LocalizationStatus::kUnverified;
    case client::LocalizationStatus::kLost:
      return LocalizationStatus::kLost;
    case client::LocalizationStatus::kAmbiguous:
      return LocalizationStatus::kAmbiguous;
    case client::LocalizationStatus::kRejected:
      return LocalizationStatus::kRejected;
    default:
      return LocalizationStatus::kNeedMoreData;
  }
}

PoseCovariance to_core(const client::PoseCovariance& c) {
  PoseCovariance out;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col)
      out(row, col) = c[static_cast<size_t>(row) * 3 + static_cast<size_t>(col)];
  }
  return out;
}

LocalizationResult to_core(const client::PoseEstimate& estimate) {
  LocalizationResult result;
  result.status = to_core(estimate.status);
  result.has_pose = estimate.has_pose;
  result.pose = Pose2(estimate.pose.x, estimate.pose.y, estimate.pose.theta);
  result.fitness = estimate.fitness_m;
  result.repeats = static_cast<int>(estimate.repeats);
  result.evaluations = static_cast<int64_t>(estimate.evaluations);
  result.compute_ms = estimate.compute_ms;  // server-side compute time
  result.rejection = estimate.rejection;
  if (estimate.anchor) {
    result.anchor = AnchorEstimate{
        estimate.anchor->timestamp_s,
        Pose2(estimate.anchor->pose.x, estimate.anchor->pose.y, estimate.anchor->pose.theta)};
  }
  if (estimate.covariance) result.covariance = to_core(*estimate.covariance);
  result.hypotheses.reserve(estimate.hypotheses.size());
  for (const client::PoseHypothesis& h : estimate.hypotheses) {
    result.hypotheses.push_back(
        {Pose2(h.pose.x, h.pose.y, h.pose.theta), to_core(h.covariance), h.evidence, h.share});
  }
  return result;
}

LocalizationResult failed_result() {
  LocalizationResult result;
  result.status = LocalizationStatus::kLost;
  result.has_pose = false;
  return result;
}

}  // namespace

RemoteLocalizer::RemoteLocalizer(client::Client& client, std::string map_name,
                                 client::SessionConfig config, RemoteLocalizerOptions options)
    : client_(client),
      map_name_(std::move(map_name)),
      config_(std::move(config)),
      options_(options) {}

Result<std::unique_ptr<RemoteLocalizer>> RemoteLocalizer::create(
    client::Client& client, const std::string& map_name, const LocalizerConfig& config,
    const RemoteLocalizerOptions& options) {
  std::unique_ptr<RemoteLocalizer> localizer(
      new RemoteLocalizer(client, map_name, to_client(config), options));
  if (Status s = localizer->open(); !s.ok()) return make_error(s.error());
  return localizer;
}

RemoteLocalizer::~RemoteLocalizer() { close(); }

Status RemoteLocalizer::open() {
  client::SessionOptions session_options;
  session_options.backoff = options_.backoff;
  client::StatusOr<std::unique_ptr<client::Session>> session =
      client_.start_session(map_name_, config_, session_options);
  if (!session.ok()) {
    return make_error("create session on map '" + map_name_ + "': " + session.status().to_string());
  }
  session_ = std::move(*session);
  session_id_ = session_->id();
  return Status::Ok();
}

void RemoteLocalizer::close() {
  if (session_ == nullptr) return;
  session_->close();
  if (options_.close_on_destroy) (void)client_.close_session(session_id_);
  session_.reset();
}

LocalizationResult RemoteLocalizer::process(const Scan& scan, const Pose2& odometry_delta) {
  if (!error_.ok() || session_ == nullptr) return failed_result();
  client::StatusOr<uint64_t> sequence = session_->send(
      to_client(scan),
      client::OdometryDelta{odometry_delta.x, odometry_delta.y, odometry_delta.theta});
  if (!sequence.ok()) {
    // The SDK refused this scan with the server's own rules: one rejected scan, as the
    // server would have answered it; the session goes on (and keeps its odometry).
    if (sequence.status().code == client::StatusCode::kInvalidArgument &&
        session_->state() != client::SessionState::kFailed) {
      LocalizationResult rejected;
      rejected.status = LocalizationStatus::kRejected;
      rejected.rejection = sequence.status().message;
      return rejected;
    }
    error_ = make_error("session " + session_id_ + ": " + sequence.status().to_string());
    return failed_result();
  }
  // Lockstep: nothing else is outstanding, so the next estimate answers this scan;
  // an older sequence can only be a leftover and is skipped.
  const auto deadline = std::chrono::steady_clock::now() + options_.answer_timeout;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    client::StatusOr<client::PoseEstimate> estimate =
        session_->next_pose(std::max(left, std::chrono::milliseconds(0)));
    if (!estimate.ok()) {
      error_ =
          make_error("session " + session_id_ + ", scan at t=" + std::to_string(scan.timestamp_s) +
                     ": " + estimate.status().to_string());
      return failed_result();
    }
    if (estimate->sequence >= *sequence) return to_core(*estimate);
  }
}

void RemoteLocalizer::reset() {
  close();
  if (Status s = open(); !s.ok()) error_ = s;
}

Status RemoteLocalizer::set_pose_hint(const Pose2& pose, const PoseCovariance& covariance) {
  if (session_ == nullptr) return make_error("no session: " + error_.error());
  client::PoseCovariance c{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) c[static_cast<size_t>(r * 3 + k)] = covariance(r, k);
  }
  const client::Status s = session_->set_pose_hint({pose.x, pose.y, pose.theta}, c);
  if (!s.ok()) return make_error(s.message);
  return Status::Ok();
}

client::SessionStats RemoteLocalizer::stats() const {
  return session_ == nullptr ? client::SessionStats{} : session_->stats();
}

}  // namespace psoloc
