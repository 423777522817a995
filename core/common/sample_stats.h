#pragma once

// Order statistics of measured samples (latencies, errors, scans to a fix): one
// definition for the server's live view and every lab report. Percentiles are
// nearest-rank, so a reported value is always one that was measured.

#include <span>
#include <vector>

namespace psoloc {

// The nearest-rank q-quantile of `sorted` (ascending): the smallest sample with at
// least a fraction q of the samples at or below it. q is clamped to [0, 1]; q = 0
// gives the minimum. NaN for no samples. O(1).
double nearest_rank_quantile_sorted(std::span<const double> sorted, double q);

// The same of unsorted samples (partially sorts the copy). O(n).
double nearest_rank_quantile(std::vector<double> values, double q);

// The median of the finite samples (the mean of the middle two for an even count);
// NaN when there is none. O(n log n).
double median(std::vector<double> values);

}  // namespace psoloc
