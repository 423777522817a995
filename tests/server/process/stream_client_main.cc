// psoloc_test_stream_client ADDRESS SESSION_ID: a robot stand-in for the fault
// tests. It attaches to the session through the SDK and streams one scan every
// 20 ms, waiting for each estimate, until it is killed. It prints one line once the
// first estimate arrived, so a test knows the stream is live before killing it.

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "psoloc/client/client.h"

namespace {

psoloc::client::Scan make_scan(double timestamp_s) {
  psoloc::client::Scan scan;
  scan.timestamp_s = timestamp_s;
  psoloc::client::Laser laser;
  laser.angle_min_rad = -1.5;
  laser.angle_increment_rad = 3.0 / 8;
  laser.range_min_m = 0.1;
  laser.range_max_m = 5.0;
  laser.ranges_m.assign(8, 1.5F);
  scan.lasers.push_back(laser);
  return scan;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s ADDRESS SESSION_ID\n", argv[0]);
    return 2;
  }
  psoloc::client::ClientOptions options;
  options.address = argv[1];
  auto client = psoloc::client::Client::create(options);
  if (!client.ok()) {
    std::fprintf(stderr, "stream-client: %s\n", client.status().to_string().c_str());
    return 1;
  }
  auto session = (*client)->attach_session(argv[2]);
  if (!session.ok()) {
    std::fprintf(stderr, "stream-client: %s\n", session.status().to_string().c_str());
    return 1;
  }
  for (uint64_t i = 0;; ++i) {
    const psoloc::client::OdometryDelta delta{i == 0 ? 0.0 : 0.01, 0.0, 0.0};
    auto sent = (*session)->send(make_scan(static_cast<double>(i) * 0.02), delta);
    if (!sent.ok()) {
      std::fprintf(stderr, "stream-client: send: %s\n", sent.status().to_string().c_str());
      return 1;
    }
    auto pose = (*session)->next_pose(std::chrono::seconds(30));
    if (!pose.ok()) {
      std::fprintf(stderr, "stream-client: %s\n", pose.status().to_string().c_str());
      return 1;
    }
    if (i == 0) {
      std::printf("stream-client: first estimate seq=%llu\n",
                  static_cast<unsigned long long>(pose->sequence));
      std::fflush(stdout);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the robot's scan rate
  }
}
