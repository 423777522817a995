// robot_loop: a robot's program on the psoloc SDK alone, with a simulated robot.
//
//   driver thread   50 Hz odometry ticks; every 8th tick a three-laser scan (6.25 Hz)
//                   -> on_scan(): Session::send(scan, odometry since the last send)
//   session         estimates arrive on SessionOptions::on_pose (SDK reader thread),
//                   connection changes on on_state (reconnects are the SDK's job)
//   control thread  50 Hz: Session::pose_at(odometry since the last send), the map
//                   pose a controller would steer by, with its age
//   main thread     runs for --seconds; opens a new session when the SDK gives up
//                   on the old one (a restarted server has forgotten it: NOT_FOUND)
//
// The simulated world is the example's own room (write it with --write-map and put it
// on the server), a robot driving an ellipse in it, noisy odometry and range noise,
// all deterministic from --seed. The true pose is printed next to every estimate and
// pose_at line so the output can be checked; a real robot has no such column.
//
//   psoloc_robot_loop --write-map room.yaml
//   psoloc_robot_loop --server 127.0.0.1:50051 --map room --map-file room.yaml --seconds 30
//                     [--seed 1] [--token T]
// --map-file uploads the file as --map first (Client::put_map_file: the server reads it
// with `psoloc map put`'s reader); without it the map must be on the server already.
//
// Output, one line each (whitespace-separated, angles in rad, times in the scans' clock):
//   state <state> [why]
//   session <id>
//   estimate <seq> <t> <status> <x> <y> <theta> truth <x> <y> <theta>   ("-" without pose)
//   pose_at <t> <x> <y> <theta> age <age_s> of <seq> truth <x> <y> <theta>
//   pose_at <t> none                                      (no verified pose yet)

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "psoloc/client/client.h"
#include "psoloc/client/se2.h"

namespace pc = psoloc::client;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kOdometryHz = 50.0;
constexpr int kTicksPerScan = 8;  // 50 Hz / 8 = 6.25 Hz scans
constexpr double kControlHz = 50.0;

// ---- The simulated world (a real robot has its drivers instead) -------------------

struct Point {
  double x, y;
};

// The room's walls, one closed polygon (m): a 6 x 4 m room with a notch at the top
// right and a chamfered top-left corner, so no rigid motion maps it onto itself.
const std::vector<Point> kRoom = {{0.0, 0.0}, {6.0, 0.0}, {6.0, 2.6}, {4.8, 2.6},
                                  {4.8, 4.0}, {1.2, 4.0}, {0.0, 2.8}};

// Writes kRoom as a psoloc wall map (docs: the wall YAML of `psoloc map put`).
bool write_room(const char* path) {
  std::ofstream out(path);
  out << "type: walls\nunit: m\npolygons:\n  - [";
  for (size_t i = 0; i < kRoom.size(); ++i) {
    out << (i ? ", " : "") << "[" << kRoom[i].x << ", " << kRoom[i].y << "]";
  }
  out << "]\nsegments: []\n";
  return static_cast<bool>(out);
}

// Distance from (x, y) along `angle` to the nearest wall, or +inf.
double cast_ray(double x, double y, double angle) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < kRoom.size(); ++i) {
    const Point a = kRoom[i], b = kRoom[(i + 1) % kRoom.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;                       // parallel
    const double t = ((a.x - x) * ey - (a.y - y) * ex) / denom;  // along the ray
    const double s = ((a.x - x) * dy - (a.y - y) * dx) / denom;  // along the wall
    if (t > 0.0 && s >= 0.0 && s <= 1.0) nearest = std::min(nearest, t);
  }
  return nearest;
}

// The robot drives an ellipse around the room's free middle, heading along it.
pc::Pose2 true_pose(double phase_rad) {
  const double cx = 2.6, cy = 1.6, rx = 1.6, ry = 0.9;
  return {cx + rx * std::cos(phase_rad), cy + ry * std::sin(phase_rad),
          std::atan2(ry * std::cos(phase_rad), -rx * std::sin(phase_rad))};
}

class SimulatedRobot {
 public:
  explicit SimulatedRobot(uint64_t seed) : random_(seed) {
    phase_ = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(random_);
    truth_ = true_pose(phase_);
    // Three lasers 120 deg apart, 120 deg field of view each, 2 deg steps.
    for (const double yaw_deg : {0.0, 120.0, -120.0}) {
      pc::Laser laser;
      const double yaw = yaw_deg * M_PI / 180.0;
      laser.mount = {0.1 * std::cos(yaw), 0.1 * std::sin(yaw), yaw};
      laser.angle_min_rad = -60.0 * M_PI / 180.0;
      laser.angle_increment_rad = 2.0 * M_PI / 180.0;
      laser.range_min_m = 0.05;
      laser.range_max_m = 8.0;
      laser.ranges_m.resize(61);
      lasers_.push_back(laser);
    }
  }

  // Advances one odometry tick: the truth moves on, the wheel odometry integrates the
  // motion with a scale error and heading noise.
  void tick() {
    phase_ += 2.0 * M_PI / 25.0 / kOdometryHz;  // one lap in 25 s (about 0.33 m/s)
    const pc::Pose2 next = true_pose(phase_);
    const pc::Pose2 motion = pc::between(truth_, next);
    truth_ = next;
    std::normal_distribution<double> scale(1.0, 0.02), heading(0.0, 0.002);
    const double s = scale(random_);
    odometry_ =
        pc::compose(odometry_, {motion.x * s, motion.y * s, motion.theta + heading(random_)});
  }

  pc::Scan scan(double timestamp_s) {
    pc::Scan scan;
    scan.timestamp_s = timestamp_s;
    std::normal_distribution<double> noise(0.0, 0.01);
    for (pc::Laser laser : lasers_) {
      const pc::Pose2 origin = pc::compose(truth_, laser.mount);
      for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
        const double r = cast_ray(origin.x, origin.y,
                                  origin.theta + laser.angle_min_rad +
                                      static_cast<double>(i) * laser.angle_increment_rad);
        laser.ranges_m[i] = r < laser.range_max_m ? static_cast<float>(r + noise(random_))
                                                  : std::numeric_limits<float>::infinity();
      }
      scan.lasers.push_back(std::move(laser));
    }
    return scan;
  }

  const pc::Pose2& odometry() const { return odometry_; }  // odom frame
  const pc::Pose2& truth() const { return truth_; }        // map frame, for printing only

 private:
  std::mt19937_64 random_;
  double phase_ = 0.0;
  pc::Pose2 truth_, odometry_;
  std::vector<pc::Laser> lasers_;
};

// ---- The robot program --------------------------------------------------------------

const char* arg_value(int argc, char** argv, const std::string& name, const char* fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (name == argv[i]) return argv[i + 1];
  }
  return fallback;
}

// What the driver, the control loop and the session callbacks share.
struct RobotState {
  std::mutex mutex;
  std::unique_ptr<pc::Session> session;
  bool sent_any = false;
  pc::Pose2 odometry_at_last_send;  // odom frame
  pc::Pose2 odometry_now;
  pc::Pose2 truth_now;
  double now_s = 0.0;
  std::map<uint64_t, pc::Pose2> truth_of_scan;  // by sequence, for printing only
};

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time, also into a pipe
  if (const char* path = arg_value(argc, argv, "--write-map", nullptr)) {
    if (!write_room(path)) {
      std::fprintf(stderr, "cannot write %s\n", path);
      return 1;
    }
    std::printf("wrote the room to %s\n", path);
    return 0;
  }
  const char* map = arg_value(argc, argv, "--map", nullptr);
  char* end = nullptr;
  const double seconds = std::strtod(arg_value(argc, argv, "--seconds", "30"), &end);
  const bool seconds_ok = *end == '\0' && seconds > 0.0;
  const uint64_t seed = std::strtoull(arg_value(argc, argv, "--seed", "1"), &end, 10);
  if (map == nullptr || !seconds_ok || *end != '\0') {
    std::fprintf(stderr,
                 "usage: %s --map NAME [--map-file YAML] [--server ADDR] [--seconds N > 0] "
                 "[--seed S] [--token T]\n"
                 "       %s --write-map FILE\n",
                 argv[0], argv[0]);
    return 2;
  }

  pc::ClientOptions options;
  options.address = arg_value(argc, argv, "--server", "127.0.0.1:50051");
  options.bearer_token = arg_value(argc, argv, "--token", "");
  options.call_deadline = std::chrono::seconds(5);
  auto client = pc::Client::create(options);
  if (!client.ok()) {
    std::fprintf(stderr, "%s\n", client.status().to_string().c_str());
    return 1;
  }

  if (const char* map_file = arg_value(argc, argv, "--map-file", nullptr)) {
    const pc::StatusOr<pc::PutMapResult> put = (*client)->put_map_file(map, map_file);
    if (!put.ok()) {
      std::fprintf(stderr, "%s\n", put.status().to_string().c_str());
      return 1;
    }
    std::printf("map %s %s\n", map, put->replaced ? "replaced" : "created");
  }

  RobotState robot;
  pc::SessionOptions session_options;
  session_options.on_state = [](pc::SessionState state, const pc::Status& why) {
    std::printf("state %s%s%s\n", std::string(pc::to_string(state)).c_str(), why.ok() ? "" : " ",
                why.ok() ? "" : why.to_string().c_str());
  };
  session_options.on_pose = [&robot](const pc::PoseEstimate& e) {
    pc::Pose2 truth;
    {
      std::lock_guard<std::mutex> lock(robot.mutex);
      // Answers come in order: older unanswered scans were coalesced by the server.
      const auto it = robot.truth_of_scan.find(e.sequence);
      if (it != robot.truth_of_scan.end()) {
        truth = it->second;
        robot.truth_of_scan.erase(robot.truth_of_scan.begin(), std::next(it));
      }
    }
    if (e.has_pose) {
      std::printf("estimate %llu %.3f %s %.3f %.3f %.3f truth %.3f %.3f %.3f\n",
                  static_cast<unsigned long long>(e.sequence), e.timestamp_s,
                  std::string(pc::to_string(e.status)).c_str(), e.pose.x, e.pose.y, e.pose.theta,
                  truth.x, truth.y, truth.theta);
    } else {
      std::printf("estimate %llu %.3f %s - - - truth %.3f %.3f %.3f\n",
                  static_cast<unsigned long long>(e.sequence), e.timestamp_s,
                  std::string(pc::to_string(e.status)).c_str(), truth.x, truth.y, truth.theta);
    }
  };
  // A new server-side session; the odometry of the next scan starts from identity.
  auto open_session = [&]() -> bool {
    auto session = (*client)->start_session(map, pc::SessionConfig().seed(seed), session_options);
    if (!session.ok()) {
      std::printf("state start_session_failed %s\n", session.status().to_string().c_str());
      return false;
    }
    std::printf("session %s\n", (*session)->id().c_str());
    std::unique_ptr<pc::Session> old;
    {
      std::lock_guard<std::mutex> lock(robot.mutex);
      old = std::move(robot.session);
      robot.session = std::move(session).value();
      robot.sent_any = false;
      robot.truth_of_scan.clear();
    }
    return true;  // `old` is destroyed here, outside the lock its callbacks take
  };
  if (!open_session()) return 1;

  std::atomic<bool> running{true};
  const Clock::time_point start = Clock::now();
  const auto period = [](double hz) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
  };

  // The driver: odometry at 50 Hz, a scan every 8th tick, each handed to the session.
  std::thread driver([&] {
    SimulatedRobot sim(seed);
    for (uint64_t tick = 0; running; ++tick) {
      std::this_thread::sleep_until(start + tick * period(kOdometryHz));
      const double now_s = static_cast<double>(tick) / kOdometryHz;
      if (tick > 0) sim.tick();
      std::lock_guard<std::mutex> lock(robot.mutex);
      robot.odometry_now = sim.odometry();
      robot.truth_now = sim.truth();
      robot.now_s = now_s;
      if (tick % kTicksPerScan != 0) continue;
      // on_scan: send() only queues, so holding the lock here never waits on the network.
      const pc::OdometryDelta delta =
          robot.sent_any ? pc::to_delta(pc::between(robot.odometry_at_last_send, sim.odometry()))
                         : pc::OdometryDelta{};
      auto sent = robot.session->send(sim.scan(now_s), delta);
      if (!sent.ok()) continue;  // a failed session; main opens a new one
      robot.sent_any = true;
      robot.odometry_at_last_send = sim.odometry();
      robot.truth_of_scan[*sent] = sim.truth();
    }
  });

  // The controller: the map pose every cycle, between the 6.25 Hz estimates.
  std::thread control([&] {
    for (uint64_t cycle = 1; running; ++cycle) {
      std::this_thread::sleep_until(start + cycle * period(kControlHz));
      std::lock_guard<std::mutex> lock(robot.mutex);
      const pc::OdometryDelta since_last_send =
          pc::to_delta(pc::between(robot.odometry_at_last_send, robot.odometry_now));
      const std::optional<pc::PoseNow> now =
          robot.sent_any ? robot.session->pose_at(since_last_send) : std::nullopt;
      if (!now) {
        std::printf("pose_at %.3f none\n", robot.now_s);
        continue;
      }
      std::printf("pose_at %.3f %.3f %.3f %.3f age %.3f of %llu truth %.3f %.3f %.3f\n",
                  robot.now_s, now->pose.x, now->pose.y, now->pose.theta, now->age_s,
                  static_cast<unsigned long long>(now->verified_sequence), robot.truth_now.x,
                  robot.truth_now.y, robot.truth_now.theta);
    }
  });

  // Supervision: the SDK reconnects by itself; it gives up (kFailed) only when the
  // server no longer knows the session or stays away past the backoff.
  const Clock::time_point stop =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    pc::SessionState state;
    {
      std::lock_guard<std::mutex> lock(robot.mutex);
      state = robot.session->state();
    }
    if (state == pc::SessionState::kFailed) open_session();
  }
  running = false;
  driver.join();
  control.join();

  std::unique_ptr<pc::Session> session;
  {
    std::lock_guard<std::mutex> lock(robot.mutex);
    session = std::move(robot.session);
  }
  const pc::SessionStats stats = session->stats();
  std::printf("stats sent %llu answered %llu coalesced %llu reconnects %llu\n",
              static_cast<unsigned long long>(stats.sent),
              static_cast<unsigned long long>(stats.answered),
              static_cast<unsigned long long>(stats.coalesced),
              static_cast<unsigned long long>(stats.reconnects));
  const std::string id = session->id();
  session->close();
  (void)(*client)->close_session(id);
  return 0;
}
