#pragma once

// RealDataset: one public log of ../shared/data ready for the real-data bench: the
// occupancy grid built from its GMapping-corrected log (as `psoloc map build`
// does, so the map is in the reference poses' frame), the raw benchmark log, the
// Kümmerle relations, and a reference pose for *every* raw scan.
//
// The reference (reference_poses/<log>.gfs_reference.txt) covers only the scans
// GMapping processed (910 of 13 631 on Intel, 440 of 7374 on aces); every other
// scan gets the odometry blend of reference_blend.h, and a spread that says how
// far that can be trusted. Every reference pose is also checked against its own
// scan (reference_fit.h).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/eval/localization_metrics.h"
#include "core/eval/trajectory_eval.h"
#include "core/io/carmen_log.h"
#include "core/map/occupancy_grid.h"
#include "tools/lab/real/reference_fit.h"

namespace psoloc {

struct RealDatasetSpec {
  std::string name;                 // "intel", "aces", "fr079", "mit-csail"
  std::filesystem::path corrected;  // stachniss_gfs_corrected/<name>-corrected.log.gz
  std::filesystem::path raw;        // kuemmerle_slam_benchmark/<name>.clf.xz
  std::filesystem::path reference;  // reference_poses/<name>.gfs_reference.txt
  std::filesystem::path relations;  // kuemmerle_slam_benchmark/<name>.relations
};

// The spec for `name` under the data directory (../shared/data layout).
RealDatasetSpec real_dataset_spec(const std::filesystem::path& data_dir, const std::string& name);

struct RealDataset {
  std::string name;
  OccupancyGrid map;
  CarmenLog log;                             // raw log (possibly a slice)
  std::vector<Pose2> odometry_deltas;        // odometry_deltas(log)
  std::vector<Relation> relations;           // only pairs inside the slice
  size_t relations_total = 0;                // pairs in the file
  std::vector<Pose2> reference;              // one per log scan (see above)
  std::vector<bool> referenced;              // true where the scan itself is in the reference file
  std::vector<double> reference_spread_m;    // |forward - backward| translation (see above)
  std::vector<double> reference_spread_rad;  // |forward - backward| heading
  ReferenceFit reference_fit;                // each scan's fit at its reference (reference_fit.h)
  double map_build_s = 0.0;
};

struct RealLoadOptions {
  double map_resolution_m = 0.05;
  size_t max_scans = 0;  // 0 = the whole raw log (--quick uses a slice)
};

// True when scan i's reference is good enough to judge a pose at `tolerance`: its
// spread is at most half the tolerance on both axes, and its own scan does not
// contradict it (reference_fit.h).
bool reference_trusted(const RealDataset& data, size_t i, const PoseTolerance& tolerance);

// Fails with the file's name when something is missing or malformed.
Result<RealDataset> load_real_dataset(const RealDatasetSpec& spec, const RealLoadOptions& options);

}  // namespace psoloc
