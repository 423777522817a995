#include "core/io/carmen_writer.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace psoloc {
namespace {

// Appends a fixed-point number with `precision` decimals (locale-independent).
void append(std::string& out, double value, int precision) {
  std::array<char, 64> buffer{};
  if (value == 0.0) value = 0.0;  // no "-0.000000"
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::fixed, precision);
  out.append(buffer.data(), result.ptr);
  out.push_back(' ');
}

void append(std::string& out, std::string_view text) {
  out.append(text);
  out.push_back(' ');
}

void append_count(std::string& out, size_t value) {
  out.append(std::to_string(value));
  out.push_back(' ');
}

void append_pose(std::string& out, const Pose2& pose) {
  append(out, pose.x, 6);
  append(out, pose.y, 6);
  append(out, normalize_angle(pose.theta), 6);
}

// ipc_timestamp ipc_hostname logger_timestamp, and the newline.
void append_stamp(std::string& out, double timestamp_s, const std::string& host) {
  append(out, timestamp_s, 6);
  append(out, host);
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), timestamp_s,
                                    std::chars_format::fixed, 6);
  out.append(buffer.data(), result.ptr);
  out.push_back('\n');
}

bool finite_pose(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// No-return readings (NaN, inf, beyond range_max) are written as range_max, the
// CARMEN convention.
double writable_range(const Laser& laser, float r) {
  if (!std::isfinite(r) || r >= laser.range_max_m) return laser.range_max_m;
  return r;
}

}  // namespace

Result<std::string> format_carmen_log(const CarmenLog& log, const CarmenWriteOptions& options) {
  std::string out;
  out.reserve(log.scans.size() * 512);
  for (const std::string& comment : options.comments) {
    out.append("# ");
    out.append(comment);
    out.push_back('\n');
  }
  for (size_t s = 0; s < log.scans.size(); ++s) {
    const LogScan& entry = log.scans[s];
    const std::string where = "scans[" + std::to_string(s) + "]";
    if (!finite_pose(entry.odometry)) return make_error(where + ".odometry is not finite");
    if (!std::isfinite(entry.timestamp_s)) return make_error(where + ".timestamp_s is not finite");
    if (entry.true_pose && !finite_pose(*entry.true_pose)) {
      return make_error(where + ".true_pose is not finite");
    }
    if (entry.scan.lasers.empty()) return make_error(where + ".scan has no laser");
    if (options.write_odom) {
      out.append("ODOM ");
      append_pose(out, entry.odometry);
      out.append("0.000000 0.000000 0.000000 ");  // tv rv accel
      append_stamp(out, entry.timestamp_s, options.hostname);
    }
    for (size_t l = 0; l < entry.scan.lasers.size(); ++l) {
      const Laser& laser = entry.scan.lasers[l];
      const std::string lwhere = where + ".scan.lasers[" + std::to_string(l) + "]";
      if (laser.ranges_m.empty()) return make_error(lwhere + ".ranges_m is empty");
      if (!(laser.range_max_m > 0.0) || !std::isfinite(laser.range_max_m)) {
        return make_error(lwhere + ".range_max_m must be finite and > 0");
      }
      if (!finite_pose(laser.mount)) return make_error(lwhere + ".mount is not finite");
      const size_t n = laser.ranges_m.size();
      if (options.laser_record == CarmenLaserRecord::kFlaser) {
        const double expected_increment = (n == 180 || n == 360)
                                              ? kPi / static_cast<double>(n)
                                              : kPi / static_cast<double>(n > 1 ? n - 1 : 1);
        if (entry.scan.lasers.size() != 1) {
          return make_error(where + ".scan has " + std::to_string(entry.scan.lasers.size()) +
                            " lasers; FLASER holds exactly one");
        }
        if (std::abs(laser.angle_min_rad + kPi / 2.0) > 1e-9 ||
            std::abs(laser.angle_increment_rad - expected_increment) > 1e-9 ||
            !(laser.mount == Pose2())) {
          return make_error(lwhere + " does not fit FLASER (needs angle_min -pi/2, the FLASER" +
                            " increment for n=" + std::to_string(n) + " and identity mount)");
        }
        out.append("FLASER ");
        append_count(out, n);
        for (const float r : laser.ranges_m) append(out, writable_range(laser, r), 4);
        append_pose(out, entry.odometry);
        append_pose(out, entry.odometry);
        append_stamp(out, entry.timestamp_s, options.hostname);
        continue;
      }
      // ROBOTLASER1 laser_type start_angle fov angular_res max_range accuracy remission_mode
      out.append("ROBOTLASER1 0 ");
      append(out, laser.angle_min_rad, 9);
      append(out, laser.angle_increment_rad * static_cast<double>(n - 1), 9);
      append(out, laser.angle_increment_rad, 9);
      append(out, laser.range_max_m, 4);
      out.append("0.0100 0 ");
      append_count(out, n);
      for (const float r : laser.ranges_m) append(out, writable_range(laser, r), 4);
      out.append("0 ");  // n_remissions
      append_pose(out, entry.odometry * laser.mount);
      append_pose(out, entry.odometry);
      out.append("0.000000 0.000000 0.000000 0.000000 0.000000 ");  // tv rv safety... turn_axis
      append_stamp(out, entry.timestamp_s, options.hostname);
    }
    if (entry.true_pose) {
      out.append("TRUEPOS ");
      append_pose(out, *entry.true_pose);
      append_pose(out, entry.odometry);
      append_stamp(out, entry.timestamp_s, options.hostname);
    }
  }
  return out;
}

Result<CarmenLog> carmen_round_trip(const CarmenLog& log) {
  Result<std::string> text = format_carmen_log(log);
  if (!text.ok()) return make_error(text.error());
  return parse_carmen_log(*text, "formatted log");
}

Status write_carmen_log(const CarmenLog& log, const std::filesystem::path& path,
                        const CarmenWriteOptions& options) {
  Result<std::string> text = format_carmen_log(log, options);
  if (!text.ok()) return make_error(path.string() + ": " + text.error());
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return make_error(path.string() + ": cannot open for writing");
  const size_t written = std::fwrite(text->data(), 1, text->size(), file);
  const bool closed = std::fclose(file) == 0;
  if (written != text->size() || !closed) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace psoloc
