#include "tools/psoloc/run/log_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "core/eval/localization_metrics.h"
#include "core/eval/trajectory_eval.h"
#include "core/io/hypotheses_csv.h"

namespace psoloc {

namespace {

// TUM holds the poses a robot may drive on: LOCALIZED only (--all adds
// UNVERIFIED). An AMBIGUOUS scan promises no pose, so it never gets a line.
bool writes_tum_line(const ScanOutcome& o, bool include_unverified) {
  const LocalizationStatus s = o.result.status;
  return o.result.has_pose && (s == LocalizationStatus::kLocalized ||
                               (include_unverified && s == LocalizationStatus::kUnverified));
}

// The 1-sigma of x (m), y (m) and theta (rad) from the covariance's diagonal.
std::optional<Eigen::Vector3d> sigmas(const LocalizationResult& r) {
  if (!r.covariance) return std::nullopt;
  return r.covariance->diagonal().cwiseMax(0.0).cwiseSqrt();
}

// The scan whose pose a verified Algorithm 4 pair reports, found by timestamp.
ScanOutcome* find_anchor(std::vector<ScanOutcome>& outcomes, double timestamp_s) {
  for (auto it = outcomes.rbegin(); it != outcomes.rend(); ++it) {
    if (std::abs(it->timestamp_s - timestamp_s) < 1e-9) return &*it;
  }
  return nullptr;
}

// An RFC 4180 field: quoted (a rejection names ranges and intervals with commas), inner
// quotes doubled; empty stays empty.
std::string csv_quoted(const std::string& text) {
  if (text.empty()) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

LogRun run_log(Localizer& localizer, const CarmenLog& log, const RunOptions& options) {
  LogRun run;
  run.log_scans = log.scans.size();
  run.outcomes.reserve(log.scans.size());
  const std::vector<Pose2> deltas = odometry_deltas(log);
  const auto start = std::chrono::steady_clock::now();
  const auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  for (size_t i = 0; i < log.scans.size(); ++i) {
    const LogScan& scan = log.scans[i];
    if (options.rate > 0.0 && i > 0) {
      // Pace by the log's own clock, scaled; in slices, so a stop during a long gap
      // in the log is seen at once.
      const double due_s = (scan.timestamp_s - log.scans.front().timestamp_s) / options.rate;
      const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(due_s));
      constexpr auto kSlice = std::chrono::milliseconds(50);
      while (!stopped() && std::chrono::steady_clock::now() + kSlice < due) {
        std::this_thread::sleep_for(kSlice);
      }
      if (!stopped()) std::this_thread::sleep_until(due);
    }
    if (stopped()) {
      run.interrupted = true;
      break;
    }
    ScanOutcome outcome;
    outcome.scan_index = scan.index;
    outcome.timestamp_s = scan.timestamp_s;
    outcome.true_pose = scan.true_pose;
    outcome.result = localizer.process(scan.scan, deltas[i]);
    if (outcome.result.anchor) {
      if (ScanOutcome* anchor = find_anchor(run.outcomes, outcome.result.anchor->timestamp_s)) {
        anchor->result.status = LocalizationStatus::kLocalized;
        anchor->result.has_pose = true;
        anchor->result.pose = outcome.result.anchor->pose;
        anchor->pose_from_anchor = true;
        if (options.on_outcome) options.on_outcome(*anchor);
      }
    }
    run.outcomes.push_back(std::move(outcome));
    if (options.on_outcome) options.on_outcome(run.outcomes.back());
    if (options.on_progress) options.on_progress(i + 1, log.scans.size());
  }
  run.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return run;
}

Status write_run_outputs(const LogRun& run, const RunOutputs& outputs) {
  if (outputs.tum_path) {
    Trajectory trajectory;
    for (const ScanOutcome& o : run.outcomes) {
      if (writes_tum_line(o, outputs.include_unverified)) {
        trajectory.push_back({o.timestamp_s, o.result.pose});
      }
    }
    if (Status s = write_tum_trajectory(trajectory, *outputs.tum_path); !s.ok()) return s;
  }
  if (outputs.report_path) {
    std::FILE* f = std::fopen(outputs.report_path->c_str(), "w");
    if (f == nullptr) return make_error(outputs.report_path->string() + ": cannot write");
    const bool with_truth =
        std::any_of(run.outcomes.begin(), run.outcomes.end(),
                    [](const ScanOutcome& o) { return o.true_pose.has_value(); });
    std::fprintf(f,
                 "scan,timestamp,status,has_pose,x,y,theta,fitness,repeats,evaluations,"
                 "compute_ms,from_anchor,hypotheses,sigma_x,sigma_y,sigma_theta,cov_xy");
    if (with_truth) std::fprintf(f, ",true_x,true_y,true_theta,err_x,err_y,err_theta_deg,err_m");
    // Last, so a reader that splits on every comma still finds the columns before it.
    std::fprintf(f, ",rejection\n");
    for (const ScanOutcome& o : run.outcomes) {
      const LocalizationResult& r = o.result;
      std::fprintf(f, "%zu,%.6f,%s,%d,%.6f,%.6f,%.6f,%.6f,%d,%lld,%.3f,%d", o.scan_index,
                   o.timestamp_s, to_string(r.status).c_str(), r.has_pose ? 1 : 0, r.pose.x,
                   r.pose.y, r.pose.theta, r.fitness, r.repeats,
                   static_cast<long long>(r.evaluations), r.compute_ms, o.pose_from_anchor ? 1 : 0);
      std::fprintf(f, ",%zu", r.hypotheses.size());
      if (const std::optional<Eigen::Vector3d> sigma = sigmas(r)) {
        std::fprintf(f, ",%.6f,%.6f,%.6f,%.9g", sigma->x(), sigma->y(), sigma->z(),
                     (*r.covariance)(0, 1));
      } else {
        std::fprintf(f, ",,,,");
      }
      if (with_truth) {
        if (o.true_pose) {
          const Pose2& t = *o.true_pose;
          std::fprintf(f, ",%.6f,%.6f,%.6f", t.x, t.y, t.theta);
          if (r.has_pose) {
            const PoseError e = pose_error(r.pose, t);
            std::fprintf(f, ",%.6f,%.6f,%.4f,%.6f", e.dx_m, e.dy_m, rad_to_deg(e.dtheta_rad),
                         e.translation_m());
          } else {
            std::fprintf(f, ",,,,");
          }
        } else {
          std::fprintf(f, ",,,,,,,");
        }
      }
      std::fprintf(f, ",%s\n", csv_quoted(r.rejection).c_str());
    }
    if (std::fclose(f) != 0) return make_error(outputs.report_path->string() + ": write failed");
    // The hypotheses beside it, so a figure can draw every candidate (render --report).
    const std::filesystem::path hypotheses_path = hypotheses_csv_path(*outputs.report_path);
    std::FILE* h = std::fopen(hypotheses_path.c_str(), "w");
    if (h == nullptr) return make_error(hypotheses_path.string() + ": cannot write");
    write_hypotheses_header(h);
    for (const ScanOutcome& o : run.outcomes) {
      write_hypotheses_rows(h, o.scan_index, o.result.hypotheses);
    }
    if (std::fclose(h) != 0) return make_error(hypotheses_path.string() + ": write failed");
  }
  return Status::Ok();
}

void print_scan_header(std::FILE* out) {
  std::fprintf(out, "%6s %14s %-14s %4s %9s %9s %8s %8s %7s %7s %7s\n", "scan", "timestamp",
               "status", "hyp", "x[m]", "y[m]", "th[deg]", "fit[m]", "rep", "ex[cm]", "ey[cm]");
}

void print_scan_line(const ScanOutcome& o, std::FILE* out) {
  const LocalizationResult& r = o.result;
  std::fprintf(out, "%6zu %14.3f %-14s %4zu", o.scan_index, o.timestamp_s,
               to_string(r.status).c_str(), r.hypotheses.size());
  if (r.has_pose) {
    std::fprintf(out, " %9.4f %9.4f %8.2f %8.4f %7d", r.pose.x, r.pose.y, rad_to_deg(r.pose.theta),
                 r.fitness, r.repeats);
    if (o.true_pose) {
      const PoseError e = pose_error(r.pose, *o.true_pose);
      std::fprintf(out, " %7.2f %7.2f  dw %.2f deg", 100.0 * e.dx_m, 100.0 * e.dy_m,
                   rad_to_deg(e.dtheta_rad));
    }
  }
  if (r.status == LocalizationStatus::kRejected) std::fprintf(out, "  %s", r.rejection.c_str());
  std::fprintf(out, "%s\n", o.pose_from_anchor ? "  anchor" : "");
}

void print_run_summary(const LogRun& run, std::FILE* out, bool per_scan) {
  int counts[kLocalizationStatusCount] = {};
  double compute_ms = 0.0;
  double max_ms = 0.0;
  std::vector<PoseError> errors;
  std::vector<int> repeats;
  for (const ScanOutcome& o : run.outcomes) {
    ++counts[static_cast<int>(o.result.status)];
    compute_ms += o.result.compute_ms;
    max_ms = std::max(max_ms, o.result.compute_ms);
    if (o.true_pose && o.result.status == LocalizationStatus::kLocalized) {
      errors.push_back(pose_error(o.result.pose, *o.true_pose));
      repeats.push_back(o.result.repeats);
    }
  }
  if (per_scan) {
    print_scan_header(out);
    for (const ScanOutcome& o : run.outcomes) print_scan_line(o, out);
  }
  const size_t n = run.outcomes.size();
  if (run.interrupted) {
    std::fprintf(out, "interrupted after %zu of %zu scans: the outputs hold those\n", n,
                 run.log_scans);
  }
  std::fprintf(out,
               "scans %zu: LOCALIZED %d, AMBIGUOUS %d, UNVERIFIED %d, LOST %d, NEED_MORE_DATA %d\n",
               n, counts[static_cast<int>(LocalizationStatus::kLocalized)],
               counts[static_cast<int>(LocalizationStatus::kAmbiguous)],
               counts[static_cast<int>(LocalizationStatus::kUnverified)],
               counts[static_cast<int>(LocalizationStatus::kLost)],
               counts[static_cast<int>(LocalizationStatus::kNeedMoreData)]);
  if (const int rejected = counts[static_cast<int>(LocalizationStatus::kRejected)]; rejected > 0) {
    std::fprintf(out, "rejected %d scans (refused by the server; --per-scan says why)\n", rejected);
  }
  std::fprintf(out, "compute: %.1f ms total, %.2f ms mean per scan, %.2f ms max\n", compute_ms,
               n > 0 ? compute_ms / static_cast<double>(n) : 0.0, max_ms);
  if (!errors.empty()) {
    const ErrorSummary s = summarize_errors(errors, repeats);
    std::fprintf(out,
                 "errors over %d localized scans with truth: mean |dx| %.2f cm, |dy| %.2f cm, "
                 "|dw| %.2f deg; max %.2f cm, %.2f deg; mean repeated %.2f\n",
                 s.count, s.mean_dx_cm, s.mean_dy_cm, s.mean_dtheta_deg, s.max_translation_cm,
                 s.max_dtheta_deg, s.mean_repeats);
    std::fprintf(out, "traps (> 15 cm or > 15 deg): %d of %d; Q_e (Eq. 6) = %.3f\n", s.traps,
                 s.count, s.quality_qe);
  }
}

}  // namespace psoloc
