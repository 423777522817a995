// stream_log: a small robot program on the psoloc SDK alone. It reads a CARMEN log
// (FLASER / ROBOTLASER1 lines; the odometry pose on each line gives the motion),
// streams every scan to a server session at the log's own pace and prints the poses
// as they arrive. Consecutive ROBOTLASER1 lines with the same timestamp are the
// lasers of one scan (psoloc's multi-laser logs, e.g. Pepper's three), as psoloc's
// own log reader groups them.
//
//   psoloc_stream_log --server 127.0.0.1:50051 --map lab --log intel.clf [--token T]
//                     [--max-scans N] [--rate R]
//   --rate R  replay speed: 1 = the log's real time (default), 2 = twice as fast,
//             0 = as fast as the server takes them

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "psoloc/client/client.h"
#include "psoloc/client/se2.h"

namespace pc = psoloc::client;

namespace {

struct LogScan {
  pc::Scan scan;
  pc::Pose2 odometry;             // odometry pose at scan time
  bool multi_laser_line = false;  // ROBOTLASER1: may share its timestamp with the next
};

// One FLASER or ROBOTLASER1 line, or false. FLASER carries no range limit: readings at
// the log's largest value are no return (fixed up by the caller).
bool parse_line(const std::string& line, LogScan* out) {
  std::istringstream in(line);
  std::string tag;
  in >> tag;
  pc::Laser laser;
  size_t n = 0;
  if (tag == "FLASER") {
    in >> n;
    laser.angle_min_rad = -M_PI / 2;
    laser.angle_increment_rad = n > 1 ? M_PI / static_cast<double>(n - 1) : 0.0;
  } else if (tag == "ROBOTLASER1") {
    double type = 0, start = 0, fov = 0, resolution = 0, range_max = 0, accuracy = 0, mode = 0;
    in >> type >> start >> fov >> resolution >> range_max >> accuracy >> mode >> n;
    laser.angle_min_rad = start;
    laser.angle_increment_rad = resolution;
    laser.range_max_m = range_max;
  } else {
    return false;
  }
  laser.ranges_m.resize(n);
  for (float& r : laser.ranges_m) in >> r;
  pc::Pose2 laser_pose, robot_pose;
  if (tag == "ROBOTLASER1") {
    size_t remissions = 0;
    in >> remissions;
    for (size_t i = 0; i < remissions; ++i) {
      double skip = 0;
      in >> skip;
    }
    in >> laser_pose.x >> laser_pose.y >> laser_pose.theta >> robot_pose.x >> robot_pose.y >>
        robot_pose.theta;
    double skip = 0;
    for (int i = 0; i < 5; ++i) in >> skip;  // tv rv forward_safety side_safety turn_axis
  } else {
    in >> laser_pose.x >> laser_pose.y >> laser_pose.theta >> robot_pose.x >> robot_pose.y >>
        robot_pose.theta;
  }
  double timestamp = 0;
  in >> timestamp;
  if (!in || n == 0) return false;
  // The laser's mount in the robot frame, from the two logged poses.
  laser.mount = pc::between(robot_pose, laser_pose);
  out->scan.timestamp_s = timestamp;
  out->scan.lasers = {std::move(laser)};
  out->odometry = robot_pose;
  out->multi_laser_line = tag == "ROBOTLASER1";
  return true;
}

const char* arg_value(int argc, char** argv, const std::string& name, const char* fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (name == argv[i]) return argv[i + 1];
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string server = arg_value(argc, argv, "--server", "127.0.0.1:50051");
  const char* map = arg_value(argc, argv, "--map", nullptr);
  const char* log_path = arg_value(argc, argv, "--log", nullptr);
  const size_t max_scans = std::strtoul(arg_value(argc, argv, "--max-scans", "0"), nullptr, 10);
  char* rate_end = nullptr;
  const char* rate_text = arg_value(argc, argv, "--rate", "1");
  const double rate = std::strtod(rate_text, &rate_end);
  if (map == nullptr || log_path == nullptr || *rate_end != '\0' || !(rate >= 0.0)) {
    std::fprintf(stderr,
                 "usage: %s --map NAME --log FILE [--server ADDR] [--token T] [--max-scans N] "
                 "[--rate R >= 0]\n",
                 argv[0]);
    return 2;
  }

  std::ifstream file(log_path);
  if (!file) {
    std::fprintf(stderr, "cannot open %s\n", log_path);
    return 1;
  }
  std::vector<LogScan> scans;
  float flaser_max = 0.0f;
  for (std::string line; std::getline(file, line);) {
    LogScan scan;
    if (!parse_line(line, &scan)) continue;
    pc::Laser& laser = scan.scan.lasers[0];
    if (laser.range_max_m == 0.0) {
      for (const float r : laser.ranges_m) flaser_max = std::max(flaser_max, r);
    }
    if (scan.multi_laser_line && !scans.empty() && scans.back().multi_laser_line &&
        scans.back().scan.timestamp_s == scan.scan.timestamp_s) {
      scans.back().scan.lasers.push_back(std::move(laser));
      continue;
    }
    if (max_scans > 0 && scans.size() >= max_scans) break;
    scans.push_back(std::move(scan));
  }
  for (LogScan& scan : scans) {
    for (pc::Laser& laser : scan.scan.lasers) {
      if (laser.range_max_m == 0.0) laser.range_max_m = flaser_max;
    }
  }
  std::printf("read %zu scans from %s\n", scans.size(), log_path);

  pc::ClientOptions options;
  options.address = server;
  options.bearer_token = arg_value(argc, argv, "--token", "");
  auto client = pc::Client::create(options);
  if (!client.ok()) {
    std::fprintf(stderr, "%s\n", client.status().to_string().c_str());
    return 1;
  }
  pc::SessionOptions session_options;
  session_options.on_pose = [](const pc::PoseEstimate& e) {
    std::printf("%llu %.3f %-14s", static_cast<unsigned long long>(e.sequence), e.timestamp_s,
                std::string(pc::to_string(e.status)).c_str());
    if (e.has_pose) std::printf(" %.3f %.3f %.3f", e.pose.x, e.pose.y, e.pose.theta);
    std::printf("\n");
  };
  session_options.on_state = [](pc::SessionState state, const pc::Status& why) {
    std::fprintf(stderr, "session %s%s%s\n", std::string(pc::to_string(state)).c_str(),
                 why.ok() ? "" : ": ", why.ok() ? "" : why.to_string().c_str());
  };
  auto session = (*client)->start_session(map, psoloc::client::SessionConfig(), session_options);
  if (!session.ok()) {
    std::fprintf(stderr, "%s\n", session.status().to_string().c_str());
    return 1;
  }
  std::printf("session %s\n", (*session)->id().c_str());

  pc::Pose2 previous = scans.empty() ? pc::Pose2{} : scans.front().odometry;
  // Paced at the log's rate: a robot's driver delivers scans at the sensor's rate,
  // and a session sized for that rate coalesces scans that arrive faster.
  const auto start = std::chrono::steady_clock::now();
  const double first_timestamp = scans.empty() ? 0.0 : scans.front().scan.timestamp_s;
  for (const LogScan& scan : scans) {
    if (rate > 0.0) {
      const double offset_s = (scan.scan.timestamp_s - first_timestamp) / rate;
      std::this_thread::sleep_until(start + std::chrono::duration<double>(offset_s));
    }
    const pc::OdometryDelta delta = pc::to_delta(pc::between(previous, scan.odometry));
    previous = scan.odometry;
    auto sent = (*session)->send(scan.scan, delta);
    if (!sent.ok()) {
      std::fprintf(stderr, "%s\n", sent.status().to_string().c_str());
      return 1;
    }
  }
  const pc::Status drained = (*session)->drain(std::chrono::minutes(10));
  (*session)->close();
  (void)(*client)->close_session((*session)->id());
  if (!drained.ok()) {
    std::fprintf(stderr, "%s\n", drained.to_string().c_str());
    return 1;
  }
  return 0;
}
