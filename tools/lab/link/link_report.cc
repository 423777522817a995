#include "tools/lab/link/link_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace psoloc {

namespace {

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string latency_row(const std::string& name, const LatencySummary& s) {
  return "| " + name + " | " + std::to_string(s.count) + " | " + fixed(s.p50_ms, 1) + " | " +
         fixed(s.p99_ms, 1) + " | " + fixed(s.max_ms, 1) + " |\n";
}

}  // namespace

std::string link_fault_table(const LinkBenchReport& report) {
  std::ostringstream out;
  out << "| fault | at [s] | duration [s] | scans sent during it | time to the next estimate "
         "after it [s] | resumed LOCALIZED | new global search | odometry gap [m] | pose_at "
         "throughout | pose_at max age [s] |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const FaultOutcome& f : report.faults) {
    out << "| " << to_string(f.fault.kind) << " | " << fixed(f.fault.at_s, 1) << " | "
        << fixed(f.fault.duration_s, 1) << " | " << f.scans_sent << " | "
        << (f.recover_s < 0.0 ? std::string("none") : fixed(f.recover_s, 2)) << " | "
        << (f.resumed_localized ? "yes" : "no") << " | " << (f.global_search_after ? "yes" : "no")
        << " | " << (f.odometry_gap_m < 0.0 ? std::string("n/a") : fixed(f.odometry_gap_m, 3))
        << " | " << (f.pose_at_throughout ? "yes" : "no") << " | "
        << (f.max_pose_age_s < 0.0 ? std::string("n/a") : fixed(f.max_pose_age_s, 2)) << " |\n";
  }
  return out.str();
}

Status write_link_report(const std::string& dir, const LinkBenchParams& params,
                         const LinkBenchReport& report, const LinkReportContext& context) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) return make_error("--out: cannot create '" + dir + "': " + error.message());
  const std::string md_path = (std::filesystem::path(dir) / "report.md").string();
  std::ofstream md(md_path);
  if (!md) return make_error("--out: cannot write '" + md_path + "'");
  md << "# Over an impaired link: one robot at " << fixed(1.0 / params.period_s, 2)
     << " Hz through the SDK\n\n";
  if (context.quick) {
    md << "**--quick: indicative only.** A shorter schedule with fewer faults.\n\n";
  }
  md << link_fault_table(report) << "\n";
  md << "Estimates: " << report.estimates << " received for " << report.scans_sent
     << " scans sent (" << report.localized << " LOCALIZED); the SDK coalesced " << report.coalesced
     << " scans into later ones (their odometry composed), the server " << report.server_dropped
     << "; " << report.reconnects << " reconnects.\n\n";
  md << "| latency (send() to pose callback) | estimates | p50 [ms] | p99 [ms] | max [ms] |\n"
     << "| --- | --- | --- | --- | --- |\n"
     << latency_row("clean link (first " + fixed(params.clean_s, 0) + " s)", report.clean)
     << latency_row("delay " + fixed(params.delay.mean_ms, 0) + " +- " +
                        fixed(params.delay.jitter_ms, 0) + " ms, away from faults",
                    report.impaired)
     << latency_row("whole run", report.all) << "\n";
  md << "Command: `" << context.command << "`  \n"
     << "Wall time: " << fixed(report.wall_s, 1) << " s  \n"
     << "Machine: " << context.machine_load << "\n\n";
  md << "How it is measured: a simulated robot (the bundled workspace's path, seed " << params.seed
     << ") sends one scan per period through the client SDK to a server behind a user-space "
        "TCP proxy (tools/lab/link/link_proxy.h). After the clean stretch every chunk of "
        "bytes is delayed by the mean plus a uniform jitter, in order. A stall holds every "
        "byte for its duration; a drop-out closes every connection and then holds the link "
        "for its duration. *Time to the next estimate* counts from the fault's end. "
        "*Resumed LOCALIZED*: the first estimate with a pose after the fault is verified. "
        "*New global search*: a NEED_MORE_DATA arrived after the fault began (the server "
        "lost the session's state). *Odometry gap*: the distance between the first verified "
        "pose after the fault and the last verified pose before it composed with every "
        "odometry delta the robot sent in between; it stays at the tracking error when no "
        "motion was lost. *pose_at*: Session::pose_at() sampled after every send from the "
        "fault's start until the next estimate: a pose at every sample (the last verified "
        "pose extrapolated by odometry), and the largest age of its verified scan. Latencies of "
        "scans sent from "
     << fixed(kLinkFaultMarginBeforeS, 0) << " s before a fault to "
     << fixed(kLinkFaultMarginAfterS, 0) << " s after it are counted only in the whole run.\n";
  if (!md) return make_error("--out: writing '" + md_path + "' failed");

  const std::string csv_path = (std::filesystem::path(dir) / "faults.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) return make_error("--out: cannot write '" + csv_path + "'");
  csv << "kind,at_s,duration_s,scans_sent,recover_s,resumed_localized,global_search_after,"
         "odometry_gap_m,pose_at_throughout,max_pose_age_s\n";
  for (const FaultOutcome& f : report.faults) {
    csv << to_string(f.fault.kind) << ',' << f.fault.at_s << ',' << f.fault.duration_s << ','
        << f.scans_sent << ',' << f.recover_s << ',' << (f.resumed_localized ? 1 : 0) << ','
        << (f.global_search_after ? 1 : 0) << ',' << f.odometry_gap_m << ','
        << (f.pose_at_throughout ? 1 : 0) << ',' << f.max_pose_age_s << '\n';
  }
  if (!csv) return make_error("--out: writing '" + csv_path + "' failed");
  return {};
}

}  // namespace psoloc
