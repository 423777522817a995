#pragma once

// The real-data experiments of `psoloc-lab bench real` (docs/results/real.md):
//  - tracking: the whole raw log from the reference start pose, scored with the
//    Kümmerle relation metric, coverage, absolute error and CPU per scan;
//  - global localization from anywhere: fresh sessions (reset()) started at
//    seeded random scans with no initial pose, fed the log from there.

#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/trajectory_eval.h"
#include "core/localize/localizer.h"
#include "core/localize/localizer_config.h"
#include "tools/lab/real/real_dataset.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {

enum class RealMethod {
  kPsoAlm,  // default_preset(): global search + multi-hypothesis ALM, Algorithm 5 tracking
  kMcl,     // the AMCL-class baseline (MclConfig defaults), uniform free-space init
  kHybrid,  // default_preset() with global.tracker mcl: PSO-ALM fix, MCL tracking
};
std::string to_string(RealMethod method);

// The configuration each method runs with (global localization on, no start pose).
// A non-empty `config_yaml` (config-file syntax) is applied on top, then the
// method's own choices (optimizer kind, tracker) again. Errors name the key.
Result<LocalizerConfig> real_method_config(RealMethod method, uint64_t seed,
                                           const std::string& config_yaml = "");

struct ScanRecord {
  LocalizationStatus status = LocalizationStatus::kNeedMoreData;
  bool has_pose = false;
  Pose2 pose;
  double compute_ms = 0.0;  // CPU time of process() (this thread), ms
};

struct TrackingRun {
  RealMethod method = RealMethod::kPsoAlm;
  std::vector<ScanRecord> scans;  // one per log scan
  RelationErrors relations;       // verified poses only
  ErrorStats translation_m;       // verified poses on referenced scans vs the reference
  ErrorStats rotation_rad;
  double verified_fraction = 0.0;  // scans with a verified pose
  double cpu_ms_per_scan = 0.0;    // mean CPU time of process(), ms
  double wall_s = 0.0;
};

// From the reference pose of scan 0 (PSO-ALM: GlobalLocalizer::start_tracking; MCL:
// a Gaussian initial pose with amcl's default covariance).
Result<TrackingRun> run_tracking(const RealDataset& data, RealMethod method, uint64_t seed,
                                 const std::string& config_yaml, Progress* progress);

struct GlobalOptions {
  int starts = 50;
  size_t follow_scans = 200;           // the session must stay correct this long after the fix
  size_t max_acquisition_scans = 300;  // no verified pose by then: a failure
  uint64_t seed = 1;                   // picks the start scans; the localizer's seed too
  PoseTolerance tolerance = kReferenceTolerance;
  std::string config_yaml;  // see real_method_config
};

struct GlobalTrial {
  size_t start_scan = 0;
  bool fixed = false;           // reported a verified pose within max_acquisition_scans
  bool wrong_fix = false;       // that first verified pose is out of tolerance
  bool wrong_later = false;     // a later verified pose (within follow_scans) is out of tolerance
  bool success = false;         // fixed, right, and every one of follow_scans correct
  size_t scans_to_fix = 0;      // scans fed up to and including the fix
  double fix_compute_ms = 0.0;  // CPU time of process() summed over those scans
  double fix_error_m = 0.0;
  double fix_error_rad = 0.0;
  size_t correct_after = 0;  // consecutive correct scans after the fix
  bool fix_judged = false;   // the fix scan's reference is trusted (reference_trusted)
  size_t judged_after = 0;   // follow-up scans with a trusted reference
  std::string outcome;       // "success", "no fix", "wrong fix", "lost after fix", ...
};

struct GlobalRun {
  RealMethod method = RealMethod::kPsoAlm;
  std::vector<GlobalTrial> trials;
  double wall_s = 0.0;
};

Result<GlobalRun> run_global(const RealDataset& data, RealMethod method,
                             const GlobalOptions& options, Progress* progress);

// The seeded start scans run_global uses.
std::vector<size_t> global_start_scans(size_t log_scans, const GlobalOptions& options);

}  // namespace psoloc
