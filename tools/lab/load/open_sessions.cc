#include "tools/lab/load/open_sessions.h"

#include <chrono>
#include <cstdio>

namespace psoloc {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

double OpenSessionsReport::rss_per_session_kib() const {
  if (sessions < 2 || rss_after_all_kib < rss_after_first_kib) return 0.0;
  return static_cast<double>(rss_after_all_kib - rss_after_first_kib) /
         static_cast<double>(sessions - 1);
}

Result<OpenSessionsReport> run_open_sessions(client::Client& client,
                                             const OpenSessionsParams& params) {
  if (params.sessions == 0) return make_error("sessions: 0, must be >= 1");
  if (params.map_name.empty()) return make_error("map_name is empty");
  OpenSessionsReport report;
  report.sessions = params.sessions;
  report.rss_measured = static_cast<bool>(params.read_rss_kib);
  auto rss = [&](uint64_t* out) -> Status {
    if (!report.rss_measured) return Status::Ok();
    Result<uint64_t> kib = params.read_rss_kib();
    if (!kib.ok()) return make_error("rss: " + kib.error());
    *out = *kib;
    return Status::Ok();
  };
  if (Status s = rss(&report.rss_before_kib); !s.ok()) return make_error(s.error());

  std::vector<std::string> ids;
  auto close_all = [&] {
    for (const std::string& id : ids) (void)client.close_session(id);
  };
  std::vector<double> create_ms;
  for (size_t i = 0; i < params.sessions; ++i) {
    client::SessionConfig config = params.config;
    config.seed(params.seed + i);
    const Clock::time_point start = Clock::now();
    client::StatusOr<client::SessionInfo> info = client.create_session(params.map_name, config);
    const double elapsed_ms = ms_since(start);
    if (!info.ok()) {
      close_all();
      return make_error("create session " + std::to_string(i + 1) + " of " +
                        std::to_string(params.sessions) + " on map '" + params.map_name +
                        "': " + info.status().to_string());
    }
    ids.push_back(info->id);
    if (i == 0) {
      report.first_create_ms = elapsed_ms;
      if (Status s = rss(&report.rss_after_first_kib); !s.ok()) {
        close_all();
        return make_error(s.error());
      }
    } else {
      create_ms.push_back(elapsed_ms);
    }
  }
  report.create = summarize_latencies(std::move(create_ms));
  Status measured = rss(&report.rss_after_all_kib);
  close_all();
  if (!measured.ok()) return make_error(measured.error());
  return report;
}

std::string summary_line(const OpenSessionsReport& report) {
  char text[512];
  std::snprintf(text, sizeof(text),
                "%zu sessions: first CreateSession %.1f ms; the others p50 %.2f ms, p99 %.2f ms, "
                "max %.2f ms",
                report.sessions, report.first_create_ms, report.create.p50_ms, report.create.p99_ms,
                report.create.max_ms);
  std::string line = text;
  if (report.rss_measured) {
    std::snprintf(text, sizeof(text),
                  "; server RSS %.1f MiB with the map, %.1f MiB after the first session, "
                  "%.1f MiB with all (%.2f MiB per further session)",
                  static_cast<double>(report.rss_before_kib) / 1024.0,
                  static_cast<double>(report.rss_after_first_kib) / 1024.0,
                  static_cast<double>(report.rss_after_all_kib) / 1024.0,
                  report.rss_per_session_kib() / 1024.0);
    line += text;
  }
  return line;
}

}  // namespace psoloc
