#include "tools/lab/load/soak_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "tools/lab/load/process_rss.h"

namespace psoloc {

RssVerdict check_rss_flat(const std::vector<RssSample>& samples, double warmup_s,
                          double tolerance_percent) {
  RssVerdict verdict;
  for (const RssSample& sample : samples) {
    if (sample.elapsed_s + 1e-9 < warmup_s) continue;
    if (verdict.samples_after_warmup == 0) {
      verdict.baseline_kib = sample.rss_kib;
      verdict.min_kib = sample.rss_kib;
    }
    ++verdict.samples_after_warmup;
    verdict.min_kib = std::min(verdict.min_kib, sample.rss_kib);
    verdict.max_kib = std::max(verdict.max_kib, sample.rss_kib);
  }
  char text[256];
  if (verdict.samples_after_warmup < 2 || verdict.baseline_kib == 0) {
    std::snprintf(text, sizeof(text), "%zu RSS samples after the %.0f s warm-up, need >= 2",
                  verdict.samples_after_warmup, warmup_s);
    verdict.message = text;
    return verdict;
  }
  const double base = static_cast<double>(verdict.baseline_kib);
  verdict.max_deviation_percent = 100.0 *
                                  std::max(static_cast<double>(verdict.max_kib) - base,
                                           base - static_cast<double>(verdict.min_kib)) /
                                  base;
  verdict.flat = verdict.max_deviation_percent <= tolerance_percent;
  std::snprintf(text, sizeof(text),
                "RSS %.1f MiB after the %.0f s warm-up, then %.1f..%.1f MiB: max deviation "
                "%.1f %% (limit %.1f %%)",
                base / 1024.0, warmup_s, static_cast<double>(verdict.min_kib) / 1024.0,
                static_cast<double>(verdict.max_kib) / 1024.0, verdict.max_deviation_percent,
                tolerance_percent);
  verdict.message = text;
  return verdict;
}

Result<SoakReport> run_soak(client::Client& client, const SoakParams& params) {
  if (!(params.sample_period_s > 0.0)) return make_error("soak: sample_period_s must be > 0");
  if (!std::isfinite(params.rss_warmup_s) || params.rss_warmup_s < 0.0) {
    return make_error("soak: rss_warmup_s must be >= 0");
  }
  if (!(params.rss_tolerance_percent > 0.0)) {
    return make_error("soak: rss_tolerance_percent must be > 0");
  }
  if (Result<uint64_t> rss = read_rss_kib(params.server_pid); !rss.ok()) {
    return make_error("soak: " + rss.error());
  }
  SoakReport report;
  std::mutex mutex;
  std::vector<std::string> rss_errors;
  LoadRunParams load = params.load;
  load.monitor_period_s = params.sample_period_s;
  const LoadMonitor monitor = [&](const LoadProgress& progress) {
    Result<uint64_t> rss = read_rss_kib(params.server_pid);
    std::lock_guard lock(mutex);
    if (!rss.ok()) {
      rss_errors.push_back(rss.error());
      return;
    }
    report.samples.push_back(RssSample{progress.elapsed_s, *rss, progress.sent, progress.answered});
    if (params.on_sample) params.on_sample(report.samples.back());
  };
  Result<LoadReport> run = run_load(client, load, monitor);
  if (!run.ok()) return make_error("soak: " + run.error());
  report.load = std::move(*run);

  report.rss = check_rss_flat(report.samples, params.rss_warmup_s, params.rss_tolerance_percent);
  if (!report.rss.flat) report.failures.push_back("RSS not flat: " + report.rss.message);
  for (const std::string& e : rss_errors) report.failures.push_back("RSS sample: " + e);
  if (report.load.error_count > 0) {
    report.failures.push_back(std::to_string(report.load.error_count) +
                              " errors, first: " + report.load.errors.front());
  }
  for (const RobotTally& robot : report.load.robots) {
    if (robot.lost > 0) {
      report.failures.push_back(
          "session " + robot.session_id + ": received " + std::to_string(robot.answered) +
          " poses for " + std::to_string(robot.sent) + " sent - " +
          std::to_string(robot.dropped + robot.coalesced) + " reported drops");
    }
    if (!robot.counters_match) {
      report.failures.push_back("session " + robot.session_id + ": GetSession counters (scans " +
                                std::to_string(robot.server_scans) + ", answered " +
                                std::to_string(robot.server_answered) + ", dropped " +
                                std::to_string(robot.server_dropped) +
                                ") disagree with the client (sent " + std::to_string(robot.sent) +
                                ", sdk-coalesced " + std::to_string(robot.coalesced) +
                                ", answered " + std::to_string(robot.answered) + ", dropped " +
                                std::to_string(robot.dropped) + ")");
    }
  }
  return report;
}

}  // namespace psoloc
