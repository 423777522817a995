#include "core/io/log_posed_scans.h"

namespace psoloc {

std::vector<PosedScan> posed_scans(const CarmenLog& log) {
  std::vector<PosedScan> posed;
  posed.reserve(log.scans.size());
  for (const LogScan& s : log.scans) posed.push_back({s.odometry, s.scan});
  return posed;
}

}  // namespace psoloc
