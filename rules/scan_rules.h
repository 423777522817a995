#pragma once

// Scan rules: what a valid scan (and the timestamp and odometry beside it) is, written
// once for everyone who checks one: the SDK before it sends (client/src), the wire
// adapter when a scan arrives (wire/scan_convert.cc) and the core (core/scan/scan.cc).
// Standard library only, header only: the SDK must not depend on the core, nor the
// core on the wire. Messages name the wire's fields (proto/psoloc/v1/types.proto), so
// the SDK and the server refuse the same scan with the same words, e.g.
// "scan.lasers[0].ranges[3] is -1, must be >= 0 (NaN or +-inf mean no return)".
//
// Readings: a finite reading >= 0 is a measurement (a return when range_min <= r <
// range_max). NaN, +inf and -inf are legal and mean no return, as sensor_msgs/LaserScan
// uses them (REP 117: +inf nothing within range_max, -inf closer than range_min, NaN an
// invalid measurement); the fitness skips them like any out-of-range reading. A negative
// finite reading is an encoding error.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace psoloc::scan_rules {

inline constexpr double kPi = 3.14159265358979323846;

// The largest range_max, m: far beyond any 2D LIDAR, and it keeps every wall point in
// float range.
inline constexpr double kMaxRangeM = 1.0e5;
// How far a laser may sit from the robot's centre, m: a laser is on the robot, so a
// mount farther out is a unit or encoding error (and overflowed the float wall points:
// found by fuzz_proto_localize_request).
inline constexpr double kMaxMountOffsetM = 100.0;
// Bounded angles keep every beam angle (angle_min + i * increment) finite: a finite but
// huge increment overflowed to inf, a NaN wall point (fuzz_proto_localize_request).
inline constexpr double kMaxAngleIncrementRad = 2.0 * kPi;  // one turn per beam
inline constexpr double kMaxAbsAngleMinRad = 8.0 * kPi;     // four turns

// One laser's fields as plain values, so each side checks its own types without copies.
struct LaserFields {
  double mount_x = 0.0;           // m, laser frame in the robot frame
  double mount_y = 0.0;           // m
  double mount_theta = 0.0;       // rad
  double angle_min = 0.0;         // rad
  double angle_increment = 0.0;   // rad
  double range_min = 0.0;         // m
  double range_max = 0.0;         // m
  const float* ranges = nullptr;  // m, range_count readings
  size_t range_count = 0;
};

// Why a field is refused, naming it; nullopt when valid.
using Refusal = std::optional<std::string>;

// Shortest text that reads back as the same number: -0.05, not -0.050000; a float
// reading as a float (-1.1, not -1.100000023841858); plain digits where they are short
// (200000, not 2e+05), an exponent beyond (7.3e+133).
template <typename Number>
std::string format_number(Number value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const double magnitude = std::abs(static_cast<double>(value));
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-5 && magnitude < 1e16);
  char buffer[64];
  const std::to_chars_result end =
      std::to_chars(buffer, buffer + sizeof buffer, value,
                    plain ? std::chars_format::fixed : std::chars_format::scientific);
  return std::string(buffer, end.ptr);
}

inline std::string indexed(std::string_view parent, size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

inline std::string member(std::string_view parent, std::string_view name) {
  return std::string(parent) + "." + std::string(name);
}

inline Refusal check_finite(double value, const std::string& path) {
  if (std::isnan(value)) return path + " is NaN";
  if (std::isinf(value)) return path + " is " + format_number(value) + ", must be finite";
  return std::nullopt;
}

// True when a reading is legal: >= 0, or NaN / +-inf (no return).
inline bool is_legal_reading(float r) { return !std::isfinite(r) || r >= 0.0F; }

// The timestamp of a scan (LocalizeRequest.timestamp), s.
inline Refusal check_timestamp(double timestamp_s, const std::string& path = "timestamp") {
  return check_finite(timestamp_s, path);
}

// The odometry delta beside a scan (LocalizeRequest.odometry): finite components.
inline Refusal check_odometry(double dx, double dy, double dtheta,
                              const std::string& path = "odometry") {
  if (Refusal r = check_finite(dx, member(path, "dx"))) return r;
  if (Refusal r = check_finite(dy, member(path, "dy"))) return r;
  return check_finite(dtheta, member(path, "dtheta"));
}

inline Refusal check_laser_count(size_t lasers, std::string_view scan_path) {
  if (lasers == 0) return std::string(scan_path) + " has no lasers";
  return std::nullopt;
}

// `path` names the laser: "scan.lasers[1]".
inline Refusal check_laser(const LaserFields& laser, const std::string& path) {
  const std::string mount = member(path, "mount");
  if (Refusal r = check_finite(laser.mount_x, member(mount, "x"))) return r;
  if (Refusal r = check_finite(laser.mount_y, member(mount, "y"))) return r;
  if (Refusal r = check_finite(laser.mount_theta, member(mount, "theta"))) return r;
  if (const double offset = std::hypot(laser.mount_x, laser.mount_y); offset > kMaxMountOffsetM) {
    return mount + " is " + format_number(offset) +
           " m from the robot centre, must be <= " + format_number(kMaxMountOffsetM);
  }
  const std::string angle_min = member(path, "angle_min");
  if (Refusal r = check_finite(laser.angle_min, angle_min)) return r;
  if (std::abs(laser.angle_min) > kMaxAbsAngleMinRad) {
    return angle_min + " is " + format_number(laser.angle_min) + ", must be within +-" +
           format_number(kMaxAbsAngleMinRad) + " rad (four turns)";
  }
  const std::string increment = member(path, "angle_increment");
  if (Refusal r = check_finite(laser.angle_increment, increment)) return r;
  if (laser.angle_increment <= 0.0 || laser.angle_increment > kMaxAngleIncrementRad) {
    return increment + " is " + format_number(laser.angle_increment) +
           ", must be > 0 and <= " + format_number(kMaxAngleIncrementRad) + " rad (one turn)";
  }
  const std::string range_min = member(path, "range_min");
  if (Refusal r = check_finite(laser.range_min, range_min)) return r;
  if (laser.range_min < 0.0) {
    return range_min + " is " + format_number(laser.range_min) + ", must be >= 0";
  }
  const std::string range_max = member(path, "range_max");
  if (Refusal r = check_finite(laser.range_max, range_max)) return r;
  if (laser.range_max <= laser.range_min || laser.range_max > kMaxRangeM) {
    return range_max + " is " + format_number(laser.range_max) + ", must be > range_min (" +
           format_number(laser.range_min) + ") and <= " + format_number(kMaxRangeM);
  }
  const std::string ranges = member(path, "ranges");
  if (laser.range_count == 0) return ranges + " is empty";
  for (size_t i = 0; i < laser.range_count; ++i) {
    if (!is_legal_reading(laser.ranges[i])) {
      return indexed(ranges, i) + " is " + format_number(laser.ranges[i]) +
             ", must be >= 0 (NaN or +-inf mean no return)";
    }
  }
  return std::nullopt;
}

// The fields of any laser type that spells them as the core's and the SDK's Laser do
// (mount.{x,y,theta}, angle_min_rad, angle_increment_rad, range_min_m, range_max_m,
// ranges_m), so neither side writes the mapping out.
template <typename LaserType>
LaserFields fields_of(const LaserType& laser) {
  return {laser.mount.x,
          laser.mount.y,
          laser.mount.theta,
          laser.angle_min_rad,
          laser.angle_increment_rad,
          laser.range_min_m,
          laser.range_max_m,
          laser.ranges_m.data(),
          laser.ranges_m.size()};
}

// Every laser of a core or SDK scan (not its timestamp: see check_timestamp), named
// "scan.lasers[i]".
template <typename ScanType>
Refusal check_scan(const ScanType& scan) {
  if (Refusal r = check_laser_count(scan.lasers.size(), "scan")) return r;
  for (size_t i = 0; i < scan.lasers.size(); ++i) {
    if (Refusal r = check_laser(fields_of(scan.lasers[i]), indexed("scan.lasers", i))) return r;
  }
  return std::nullopt;
}

}  // namespace psoloc::scan_rules
