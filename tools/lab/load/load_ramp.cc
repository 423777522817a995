#include "tools/lab/load/load_ramp.h"

namespace psoloc {

std::vector<size_t> ramp_session_counts(size_t max_sessions) {
  std::vector<size_t> counts;
  for (size_t n : {10, 20}) {
    if (n <= max_sessions) counts.push_back(n);
  }
  for (size_t n = 40; n <= max_sessions; n += 20) counts.push_back(n);
  if (max_sessions > 0 && (counts.empty() || counts.back() != max_sessions)) {
    counts.push_back(max_sessions);
  }
  return counts;
}

RampKnee find_knee(const std::vector<LoadReport>& steps, double p99_limit_ms) {
  RampKnee knee;
  for (const LoadReport& step : steps) {
    if (!step.sustained(p99_limit_ms)) {
      knee.first_failed = step.sessions;
      break;
    }
    knee.sustained_sessions = step.sessions;
  }
  return knee;
}

}  // namespace psoloc
