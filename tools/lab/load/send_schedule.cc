#include "tools/lab/load/send_schedule.h"

#include <cmath>
#include <string>

namespace psoloc {

Result<SendSchedule> SendSchedule::create(const SendScheduleParams& params) {
  if (params.sessions == 0) return make_error("sessions is 0, must be >= 1");
  if (!std::isfinite(params.hz) || params.hz <= 0.0) {
    return make_error("hz is " + std::to_string(params.hz) + ", must be > 0");
  }
  if (!std::isfinite(params.duration_s) || params.duration_s <= 0.0) {
    return make_error("duration_s is " + std::to_string(params.duration_s) + ", must be > 0");
  }
  // The small epsilon keeps 2 s at 6.25 Hz at 12 scans despite rounding.
  const double scans = std::floor(params.duration_s * params.hz + 1e-9);
  if (scans < 1.0) {
    return make_error("duration_s * hz is " + std::to_string(params.duration_s * params.hz) +
                      ", must give at least one scan per session");
  }
  if (scans * static_cast<double>(params.sessions) > 1e9) {
    return make_error("sessions * duration_s * hz is over 1e9 scans");
  }
  return SendSchedule(params, static_cast<size_t>(scans));
}

SendEvent SendSchedule::event(size_t j) const {
  SendEvent e;
  e.session = j % params_.sessions;
  e.scan = j / params_.sessions;
  e.offset_s = offset_s(e.session, e.scan);
  return e;
}

double SendSchedule::offset_s(size_t session, size_t scan) const {
  const double n = static_cast<double>(params_.sessions);
  return (static_cast<double>(scan) * n + static_cast<double>(session)) / (n * params_.hz);
}

}  // namespace psoloc
