#include "server/convert/scan_convert.h"

#include <cmath>

#include "server/convert/field_check.h"
#include "server/convert/pose_convert.h"

namespace psoloc {

using convert::check_finite;
using convert::field;
using convert::format_number;
using convert::indexed;

v1::Scan to_proto(const Scan& scan) {
  v1::Scan out;
  for (const Laser& laser : scan.lasers) {
    v1::Laser* l = out.add_lasers();
    *l->mutable_mount() = to_proto(laser.mount);
    l->set_angle_min(laser.angle_min_rad);
    l->set_angle_increment(laser.angle_increment_rad);
    l->set_range_min(laser.range_min_m);
    l->set_range_max(laser.range_max_m);
    l->mutable_ranges()->Add(laser.ranges_m.begin(), laser.ranges_m.end());
  }
  return out;
}

size_t beam_count(const v1::Scan& scan) {
  size_t beams = 0;
  for (const v1::Laser& laser : scan.lasers()) beams += static_cast<size_t>(laser.ranges_size());
  return beams;
}

namespace {

Result<Laser> laser_from_proto(const v1::Laser& in, const std::string& path) {
  Laser laser;
  Result<Pose2> mount = from_proto(in.mount(), field(path, "mount"));
  if (!mount.ok()) return make_error(mount.error());
  laser.mount = *mount;
  PSOLOC_RETURN_IF_ERROR(check_finite(in.angle_min(), field(path, "angle_min")));
  const std::string increment = field(path, "angle_increment");
  PSOLOC_RETURN_IF_ERROR(check_finite(in.angle_increment(), increment));
  if (in.angle_increment() <= 0.0) {
    return make_error(increment + " is " + format_number(in.angle_increment()) + ", must be > 0");
  }
  const std::string range_min = field(path, "range_min");
  PSOLOC_RETURN_IF_ERROR(check_finite(in.range_min(), range_min));
  if (in.range_min() < 0.0) {
    return make_error(range_min + " is " + format_number(in.range_min()) + ", must be >= 0");
  }
  const std::string range_max = field(path, "range_max");
  PSOLOC_RETURN_IF_ERROR(check_finite(in.range_max(), range_max));
  if (in.range_max() <= in.range_min()) {
    return make_error(range_max + " is " + format_number(in.range_max()) +
                      ", must be > range_min (" + format_number(in.range_min()) + ")");
  }
  const std::string ranges = field(path, "ranges");
  if (in.ranges().empty()) return make_error(ranges + " is empty");
  for (int j = 0; j < in.ranges_size(); ++j) {
    const float r = in.ranges(j);
    if (std::isnan(r)) return make_error(indexed(ranges, static_cast<size_t>(j)) + " is NaN");
    if (std::isfinite(r) && r < 0.0F) {
      return make_error(indexed(ranges, static_cast<size_t>(j)) + " is " + format_number(r) +
                        ", must be >= 0 (use +inf for no return)");
    }
  }
  laser.angle_min_rad = in.angle_min();
  laser.angle_increment_rad = in.angle_increment();
  laser.range_min_m = in.range_min();
  laser.range_max_m = in.range_max();
  laser.ranges_m.assign(in.ranges().begin(), in.ranges().end());
  return laser;
}

}  // namespace

Result<Scan> from_proto(const v1::Scan& scan, double timestamp_s, const std::string& path) {
  if (scan.lasers().empty()) return make_error(path + " has no lasers");
  Scan out;
  out.timestamp_s = timestamp_s;
  out.lasers.reserve(static_cast<size_t>(scan.lasers_size()));
  for (int i = 0; i < scan.lasers_size(); ++i) {
    Result<Laser> laser =
        laser_from_proto(scan.lasers(i), indexed(field(path, "lasers"), static_cast<size_t>(i)));
    if (!laser.ok()) return make_error(laser.error());
    out.lasers.push_back(std::move(laser).value());
  }
  // The core's own checks too (mount and range bounds), so nothing the core would
  // refuse gets past the wire.
  if (Status s = validate(out); !s.ok()) return make_error(s.error());
  return out;
}

}  // namespace psoloc
