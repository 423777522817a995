#include "ros/bridge/scan_assembler.h"

#include <algorithm>
#include <cmath>

namespace psoloc::bridge {

ScanAssembler::ScanAssembler(size_t laser_count, double sync_tolerance_s)
    : laser_count_(std::max<size_t>(laser_count, 1)),
      sync_tolerance_s_(std::max(sync_tolerance_s, 0.0)),
      group_(laser_count_) {}

std::vector<AssembledScan> ScanAssembler::add(LaserReading reading) {
  std::vector<AssembledScan> out;
  if (reading.laser_index >= laser_count_ || !std::isfinite(reading.stamp_s)) return out;
  // Older than a scan already handed on: its odometry delta is gone.
  if (last_scan_stamp_s_ && reading.stamp_s <= *last_scan_stamp_s_) {
    ++stats_.stale;
    return out;
  }
  if (group_first_stamp_s_) {
    const double offset = reading.stamp_s - *group_first_stamp_s_;
    const bool slot_taken = group_[reading.laser_index].has_value();
    if (offset < -sync_tolerance_s_) {
      ++stats_.stale;  // before the open group's window: that moment has passed
      return out;
    }
    // Past the window, or the same laser again (it fired twice): the group is done.
    if (offset > sync_tolerance_s_ || slot_taken) out.push_back(close_group());
  }
  if (!group_first_stamp_s_) group_first_stamp_s_ = reading.stamp_s;
  group_[reading.laser_index] = std::move(reading);
  if (std::all_of(group_.begin(), group_.end(), [](const auto& r) { return r.has_value(); })) {
    out.push_back(close_group());
  }
  return out;
}

std::optional<AssembledScan> ScanAssembler::flush() {
  if (!group_first_stamp_s_) return std::nullopt;
  return close_group();
}

AssembledScan ScanAssembler::close_group() {
  AssembledScan out;
  double earliest = *group_first_stamp_s_;
  double latest = *group_first_stamp_s_;
  for (std::optional<LaserReading>& slot : group_) {
    if (!slot) {
      ++out.missing_lasers;
      continue;
    }
    earliest = std::min(earliest, slot->stamp_s);
    latest = std::max(latest, slot->stamp_s);
    out.scan.lasers.push_back(std::move(slot->laser));
    slot.reset();
  }
  out.scan.timestamp_s = earliest;
  ++(out.missing_lasers == 0 ? stats_.complete : stats_.partial);
  // A message at or before the group's latest stamp arrives too late to join it.
  last_scan_stamp_s_ = latest;
  group_first_stamp_s_.reset();
  return out;
}

}  // namespace psoloc::bridge
