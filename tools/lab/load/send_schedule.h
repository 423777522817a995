#pragma once

// SendSchedule: when each simulated robot sends each scan in `bench load` / `soak`.
// Open loop: robot r sends scan k at offset(r) + k / hz whatever the server does, so
// a server that falls behind sees scans pile up and must coalesce them. The robots'
// phases are spread evenly over one period (robots are not synchronised), so the
// merged timeline is a single arithmetic sequence: event j is robot j % N's scan
// j / N at j / (N * hz). One driver thread walks it in order.

#include <cstddef>

#include "core/common/result.h"

namespace psoloc {

struct SendScheduleParams {
  size_t sessions = 1;       // robots streaming at once
  double hz = 6.25;          // scans per second per robot (the paper's LIDAR rate)
  double duration_s = 10.0;  // s of streaming; each robot sends floor(duration * hz) scans
};

struct SendEvent {
  size_t session = 0;     // robot index, 0-based
  size_t scan = 0;        // that robot's scan index, 0-based
  double offset_s = 0.0;  // s after the schedule's start
};

class SendSchedule {
 public:
  // Fails naming the field: sessions == 0, hz not finite or <= 0, duration not
  // finite or <= 0, or fewer than one scan per robot.
  static Result<SendSchedule> create(const SendScheduleParams& params);

  size_t sessions() const { return params_.sessions; }
  double hz() const { return params_.hz; }
  size_t scans_per_session() const { return scans_per_session_; }
  size_t size() const { return params_.sessions * scans_per_session_; }
  // Event j of the merged timeline, j < size(); offsets never decrease with j. O(1).
  SendEvent event(size_t j) const;
  // When robot `session` sends its scan `scan`. O(1).
  double offset_s(size_t session, size_t scan) const;

 private:
  explicit SendSchedule(const SendScheduleParams& params, size_t scans_per_session)
      : params_(params), scans_per_session_(scans_per_session) {}
  SendScheduleParams params_;
  size_t scans_per_session_;
};

}  // namespace psoloc
