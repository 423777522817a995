#pragma once

// Test support for the SDK tests: an in-process PsolocServer on port 0 (the server
// tests' ServerHarness) and SDK scans.

#include <chrono>
#include <memory>
#include <string>

#include "psoloc/client/client.h"
#include "tests/server/server_test_support.h"

namespace psoloc::testing {

inline std::unique_ptr<client::Client> make_client(const std::string& address,
                                                   const std::string& token = "") {
  client::ClientOptions options;
  options.address = address;
  options.bearer_token = token;
  options.call_deadline = std::chrono::seconds(10);
  options.reconnect.initial_delay = std::chrono::milliseconds(20);
  options.reconnect.max_delay = std::chrono::milliseconds(200);
  client::StatusOr<std::unique_ptr<client::Client>> c = client::Client::create(options);
  return c.ok() ? std::move(*c) : nullptr;
}

// The server tests' room_map as the SDK's type: a 4 x 3 m room.
inline client::Map sdk_room_map(const std::string& name = "room") {
  client::WallMap walls;
  walls.polygons.push_back({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  return {name, walls};
}

// One laser, `beams` beams over 180 deg, all reading `range_m`.
inline client::Scan sdk_scan(double timestamp_s, int beams = 8, float range_m = 1.5F) {
  client::Scan scan;
  scan.timestamp_s = timestamp_s;
  client::Laser laser;
  laser.angle_min_rad = -1.5;
  laser.angle_increment_rad = 3.0 / beams;
  laser.range_min_m = 0.1;
  laser.range_max_m = 5.0;
  laser.ranges_m.assign(static_cast<size_t>(beams), range_m);
  scan.lasers.push_back(laser);
  return scan;
}

inline client::SessionOptions fast_backoff_options() {
  client::SessionOptions options;
  options.backoff.initial_delay = std::chrono::milliseconds(20);
  options.backoff.max_delay = std::chrono::milliseconds(200);
  options.backoff.max_attempts = 20;
  return options;
}

}  // namespace psoloc::testing
