#pragma once

// A log's scans at the poses it recorded with them: what a map is built from. In a
// corrected log (GMapping's) those poses are the corrected ones; in a raw log they
// are the odometry.

#include <vector>

#include "core/io/carmen_log.h"
#include "core/mapping/occupancy_mapping.h"

namespace psoloc {

std::vector<PosedScan> posed_scans(const CarmenLog& log);

}  // namespace psoloc
