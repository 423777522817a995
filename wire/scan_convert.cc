#include "wire/scan_convert.h"

#include "rules/scan_rules.h"
#include "wire/pose_convert.h"

namespace psoloc {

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

Result<Scan> from_proto(const v1::Scan& scan, double timestamp_s, const std::string& path) {
  if (scan_rules::Refusal r =
          scan_rules::check_laser_count(static_cast<size_t>(scan.lasers_size()), path)) {
    return make_error(*r);
  }
  Scan out;
  out.timestamp_s = timestamp_s;
  out.lasers.reserve(static_cast<size_t>(scan.lasers_size()));
  for (int i = 0; i < scan.lasers_size(); ++i) {
    const v1::Laser& in = scan.lasers(i);
    // The rules on the message itself, before anything is copied.
    const scan_rules::LaserFields fields{
        in.mount().x(), in.mount().y(),       in.mount().theta(),
        in.angle_min(), in.angle_increment(), in.range_min(),
        in.range_max(), in.ranges().data(),   static_cast<size_t>(in.ranges_size())};
    if (scan_rules::Refusal r = scan_rules::check_laser(
            fields,
            scan_rules::indexed(scan_rules::member(path, "lasers"), static_cast<size_t>(i)))) {
      return make_error(*r);
    }
    Laser laser;
    laser.mount = Pose2(in.mount().x(), in.mount().y(), normalize_angle(in.mount().theta()));
    laser.angle_min_rad = in.angle_min();
    laser.angle_increment_rad = in.angle_increment();
    laser.range_min_m = in.range_min();
    laser.range_max_m = in.range_max();
    laser.ranges_m.assign(in.ranges().begin(), in.ranges().end());
    out.lasers.push_back(std::move(laser));
  }
  return out;
}

}  // namespace psoloc
