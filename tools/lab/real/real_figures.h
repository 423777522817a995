#pragma once

// The real-data bench's figures: the map with the reference and estimated
// trajectories, and the translational error over time.

#include <string>
#include <vector>

#include "core/common/result.h"
#include "tools/lab/real/real_dataset.h"
#include "tools/lab/real/real_experiments.h"

namespace psoloc {

// The grid, the reference trajectory (green) and each run's verified poses.
Result<std::string> trajectory_figure_svg(const RealDataset& data,
                                          const std::vector<TrackingRun>& runs);

// |p_est - p_ref| per referenced scan for each run (gaps where it had no verified pose).
std::string error_figure_svg(const RealDataset& data, const std::vector<TrackingRun>& runs);

}  // namespace psoloc
