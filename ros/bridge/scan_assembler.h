#pragma once

// ScanAssembler: one psoloc scan from the messages of one or several lasers that
// fired at about the same time (one LaserScan per laser, any arrival order). A scan
// is complete when every laser has a message within `sync_tolerance_s` of the
// group's first; a message beyond that window closes the group early, so a laser
// that stops publishing degrades the scan instead of stalling localization (the
// CLI does the same with a log's missing laser lines: fewer lasers in that scan).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "psoloc/client/types.h"

namespace psoloc::bridge {

// One laser message in psoloc's terms; `laser.mount` is the laser frame in the
// robot (base) frame at the message's time, e.g. from TF base->laser.
struct LaserReading {
  size_t laser_index = 0;  // position in the node's scan_topics
  double stamp_s = 0.0;    // the message's header stamp
  client::Laser laser;
};

struct AssembledScan {
  client::Scan scan;          // lasers in laser_index order; timestamp = earliest stamp
  size_t missing_lasers = 0;  // lasers that sent nothing within the window
};

struct ScanAssemblerStats {
  uint64_t complete = 0;  // scans with every laser
  uint64_t partial = 0;   // scans closed with lasers missing
  uint64_t stale = 0;     // messages older than the open group or the last scan: dropped
};

class ScanAssembler {
 public:
  // laser_count >= 1; sync_tolerance_s >= 0 (0: lasers must carry equal stamps).
  ScanAssembler(size_t laser_count, double sync_tolerance_s);

  // Adds one message; returns the scans it completes, oldest first (none, the open
  // group closed early, and/or the group this message completed). A laser_index
  // out of range is the caller's bug: the reading is ignored.
  std::vector<AssembledScan> add(LaserReading reading);

  // Closes the open group as it is (e.g. at the end of a bag); nothing when none.
  std::optional<AssembledScan> flush();

  const ScanAssemblerStats& stats() const { return stats_; }
  size_t laser_count() const { return laser_count_; }

 private:
  AssembledScan close_group();

  size_t laser_count_;
  double sync_tolerance_s_;
  std::vector<std::optional<LaserReading>> group_;  // one slot per laser
  std::optional<double> group_first_stamp_s_;       // stamp of the open group's first message
  std::optional<double> last_scan_stamp_s_;
  ScanAssemblerStats stats_;
};

}  // namespace psoloc::bridge
