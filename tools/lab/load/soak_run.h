#pragma once

// run_soak: `psoloc-lab bench soak` (issue 6). Sessions stream continuously (run_load)
// while the server's RSS is sampled; the soak passes when
//   - RSS stays within rss_tolerance_percent of its value at the end of the warm-up,
//   - no errors (send errors, reconnects, failed sessions, timeouts),
//   - every session received sent - reported drops poses (nothing lost) and its
//     GetSession counters agree.
// With an in-process server the sampled process is this one (server and clients).

#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "psoloc/client/client.h"
#include "tools/lab/load/load_run.h"

namespace psoloc {

struct RssSample {
  double elapsed_s = 0.0;  // since streaming started
  uint64_t rss_kib = 0;
  uint64_t sent = 0;      // scans sent so far
  uint64_t answered = 0;  // estimates received so far
};

struct RssVerdict {
  bool flat = false;
  uint64_t baseline_kib = 0;  // the first sample at or after the warm-up
  uint64_t min_kib = 0;       // over the samples after the warm-up
  uint64_t max_kib = 0;
  double max_deviation_percent = 0.0;  // largest |sample - baseline| / baseline
  size_t samples_after_warmup = 0;
  std::string message;  // why not flat, or a one-line summary
};

// Needs at least two samples at or after warmup_s. O(n).
RssVerdict check_rss_flat(const std::vector<RssSample>& samples, double warmup_s,
                          double tolerance_percent);

struct SoakParams {
  LoadRunParams load;            // load.warmup_s is for latency only
  double sample_period_s = 5.0;  // s between RSS samples
  double rss_warmup_s = 60.0;    // s before RSS must be flat
  double rss_tolerance_percent = 10.0;
  pid_t server_pid = 0;                             // 0 = this process (in-process server)
  std::function<void(const RssSample&)> on_sample;  // each sample as taken; may be empty
};

struct SoakReport {
  LoadReport load;
  std::vector<RssSample> samples;
  RssVerdict rss;
  std::vector<std::string> failures;  // empty = passed
  bool passed() const { return failures.empty(); }
};

Result<SoakReport> run_soak(client::Client& client, const SoakParams& params);

}  // namespace psoloc
