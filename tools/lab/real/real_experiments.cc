#include "tools/lab/real/real_experiments.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "core/common/random.h"
#include "core/eval/localization_metrics.h"
#include "core/io/localizer_config_yaml.h"
#include "core/localize/global_localizer.h"
#include "core/localize/make_localizer.h"

namespace psoloc {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// This thread's CPU time, ms: on a shared machine the wall time inside process()
// mostly measures the other processes (load 16 on 2 cores inflated it ~10x).
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// process() with its CPU time written into compute_ms.
LocalizationResult timed_process(Localizer& localizer, const Scan& scan, const Pose2& delta) {
  const double start = thread_cpu_ms();
  LocalizationResult r = localizer.process(scan, delta);
  r.compute_ms = thread_cpu_ms() - start;
  return r;
}

}  // namespace

std::string to_string(RealMethod method) {
  switch (method) {
    case RealMethod::kPsoAlm:
      return "PSO-ALM";
    case RealMethod::kMcl:
      return "MCL";
    case RealMethod::kHybrid:
      return "hybrid";
  }
  return "?";
}

Result<LocalizerConfig> real_method_config(RealMethod method, uint64_t seed,
                                           const std::string& config_yaml) {
  LocalizerConfig config = default_preset();
  config.seed = seed;
  if (method == RealMethod::kMcl) config.mcl = MclConfig{};  // nav2_amcl's defaults
  if (!config_yaml.empty()) {
    Result<LocalizerConfig> parsed = parse_localizer_config(config_yaml, "--config", config);
    if (!parsed.ok()) return make_error(parsed.error());
    config = *parsed;
  }
  if (method == RealMethod::kMcl) {
    config.optimizer.kind = OptimizerKind::kMcl;
    config.mcl.global_localization = true;
  } else {
    config.global.enabled = true;
    config.global.tracker =
        method == RealMethod::kHybrid ? GlobalTracker::kMcl : GlobalTracker::kAlm;
  }
  return config;
}

Result<TrackingRun> run_tracking(const RealDataset& data, RealMethod method, uint64_t seed,
                                 const std::string& config_yaml, Progress* progress) {
  Result<LocalizerConfig> resolved = real_method_config(
      method == RealMethod::kPsoAlm ? method : RealMethod::kMcl, seed, config_yaml);
  if (!resolved.ok()) return make_error(resolved.error());
  LocalizerConfig config = *resolved;
  const Pose2 start_pose = data.reference.front();
  if (method != RealMethod::kPsoAlm) {
    // amcl with a given initial pose (its default initial covariance).
    config.mcl.global_localization = false;
    config.mcl.initial_std_m = MclConfig{}.initial_std_m;
    config.mcl.initial_std_rad = MclConfig{}.initial_std_rad;
    config.initial_pose = start_pose;
  }
  Result<std::unique_ptr<Localizer>> made = make_localizer(data.map, config);
  if (!made.ok()) return make_error(made.error());
  Localizer& localizer = **made;
  if (method == RealMethod::kPsoAlm) {
    auto* global = dynamic_cast<GlobalLocalizer*>(&localizer);
    if (global == nullptr)
      return make_error("the default configuration did not make a GlobalLocalizer");
    global->start_tracking(start_pose);
  }

  TrackingRun run;
  run.method = method;
  const auto start = std::chrono::steady_clock::now();
  const size_t n = data.log.scans.size();
  run.scans.resize(n);
  Trajectory verified;
  std::vector<double> translation, rotation;
  double compute_ms = 0.0;
  size_t verified_count = 0;
  for (size_t i = 0; i < n; ++i) {
    const LocalizationResult r = timed_process(localizer, data.log.scans[i].scan,
                                               i == 0 ? Pose2() : data.odometry_deltas[i]);
    run.scans[i] = {r.status, r.has_pose, r.pose, r.compute_ms};
    compute_ms += r.compute_ms;
    if (r.status == LocalizationStatus::kLocalized && r.has_pose) {
      ++verified_count;
      verified.push_back({data.log.scans[i].timestamp_s, r.pose});
      if (data.referenced[i]) {
        const PoseError e = pose_error(r.pose, data.reference[i]);
        translation.push_back(e.translation_m());
        rotation.push_back(e.dtheta_rad);
      }
    }
    if (progress != nullptr) progress->tick();
  }
  // find_pose() bisects: the log's ipc timestamps step back in ~5 % of the scans
  // (by up to 0.6 s on Intel), so the trajectory must be sorted first.
  std::sort(verified.begin(), verified.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });
  run.relations = relation_errors(verified, data.relations);
  run.translation_m = error_stats(translation);
  run.rotation_rad = error_stats(rotation);
  run.verified_fraction = static_cast<double>(verified_count) / static_cast<double>(n);
  run.cpu_ms_per_scan = compute_ms / static_cast<double>(n);
  run.wall_s = seconds_since(start);
  return run;
}

std::vector<size_t> global_start_scans(size_t log_scans, const GlobalOptions& options) {
  // Leave room for the acquisition and the follow-up window when the log allows.
  const size_t needed = options.max_acquisition_scans + options.follow_scans + 1;
  const size_t range = log_scans > needed ? log_scans - needed : std::max<size_t>(1, log_scans / 2);
  Rng rng(options.seed);
  std::vector<size_t> starts;
  starts.reserve(static_cast<size_t>(std::max(0, options.starts)));
  for (int k = 0; k < options.starts; ++k) starts.push_back(rng.uniform_index(range));
  return starts;
}

Result<GlobalRun> run_global(const RealDataset& data, RealMethod method,
                             const GlobalOptions& options, Progress* progress) {
  Result<LocalizerConfig> config = real_method_config(method, options.seed, options.config_yaml);
  if (!config.ok()) return make_error(config.error());
  Result<std::unique_ptr<Localizer>> made = make_localizer(data.map, *config);
  if (!made.ok()) return make_error(made.error());
  Localizer& localizer = **made;
  GlobalRun run;
  run.method = method;
  const auto start_time = std::chrono::steady_clock::now();
  const size_t n = data.log.scans.size();
  for (size_t start : global_start_scans(n, options)) {
    GlobalTrial trial;
    trial.start_scan = start;
    localizer.reset();  // a fresh session: no pose, no hypotheses, seed restored
    size_t k = start;
    LocalizationResult r;
    for (; k < n; ++k) {
      r = timed_process(localizer, data.log.scans[k].scan,
                        k == start ? Pose2() : data.odometry_deltas[k]);
      trial.fix_compute_ms += r.compute_ms;
      if (r.status == LocalizationStatus::kLocalized && r.has_pose) break;
      if (k - start + 1 >= options.max_acquisition_scans) {
        k = n;  // budget spent
        break;
      }
    }
    if (k >= n) {
      trial.outcome = "no fix";
    } else {
      trial.fixed = true;
      trial.scans_to_fix = k - start + 1;
      const PoseError e = pose_error(r.pose, data.reference[k]);
      trial.fix_error_m = e.translation_m();
      trial.fix_error_rad = e.dtheta_rad;
      // Only a scan whose reference is trusted can judge a pose (real_dataset.h); an
      // untrusted scan counts as correct when the session has a pose there.
      trial.fix_judged = reference_trusted(data, k, options.tolerance);
      trial.wrong_fix =
          trial.fix_judged && !within_tolerance(r.pose, data.reference[k], options.tolerance);
      trial.outcome = trial.wrong_fix ? "wrong fix" : "success";
      // The session must stay correct for the next follow_scans scans (stop at the first miss).
      for (size_t j = k + 1; !trial.wrong_fix && j <= k + options.follow_scans; ++j) {
        if (j >= n) {
          trial.outcome = "log ended";
          break;
        }
        const LocalizationResult f =
            timed_process(localizer, data.log.scans[j].scan, data.odometry_deltas[j]);
        const bool judged = reference_trusted(data, j, options.tolerance);
        trial.judged_after += judged;
        const bool ok = f.has_pose &&
                        (!judged || within_tolerance(f.pose, data.reference[j], options.tolerance));
        if (f.status == LocalizationStatus::kLocalized && f.has_pose && !ok) {
          trial.wrong_later = true;
        }
        if (!ok) {
          trial.outcome = trial.wrong_later ? "wrong verified pose after fix" : "lost after fix";
          break;
        }
        ++trial.correct_after;
      }
      trial.success = !trial.wrong_fix && trial.correct_after >= options.follow_scans;
    }
    run.trials.push_back(trial);
    if (progress != nullptr) progress->tick();
  }
  run.wall_s = seconds_since(start_time);
  return run;
}

}  // namespace psoloc
