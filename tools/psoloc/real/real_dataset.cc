#include "tools/psoloc/real/real_dataset.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>

#include "core/mapping/occupancy_mapping.h"

namespace psoloc {

RealDatasetSpec real_dataset_spec(const std::filesystem::path& data_dir, const std::string& name) {
  RealDatasetSpec spec;
  spec.name = name;
  spec.corrected = data_dir / "stachniss_gfs_corrected" / (name + "-corrected.log.gz");
  spec.raw = data_dir / "kuemmerle_slam_benchmark" / (name + ".clf.xz");
  spec.reference = data_dir / "reference_poses" / (name + ".gfs_reference.txt");
  spec.relations = data_dir / "kuemmerle_slam_benchmark" / (name + ".relations");
  return spec;
}

Result<RealDataset> load_real_dataset(const RealDatasetSpec& spec, const RealLoadOptions& options) {
  for (const auto& path : {spec.corrected, spec.raw, spec.reference, spec.relations}) {
    if (!std::filesystem::exists(path)) return make_error(path.string() + ": not found");
  }
  RealDataset data;
  data.name = spec.name;

  // The map: `psoloc map build` on the corrected log (FLASER poses are corrected).
  const auto start = std::chrono::steady_clock::now();
  Result<CarmenLog> corrected = read_carmen_log(spec.corrected);
  if (!corrected.ok()) return make_error(corrected.error());
  std::vector<PosedScan> posed;
  posed.reserve(corrected->scans.size());
  for (const LogScan& s : corrected->scans) posed.push_back({s.odometry, s.scan});
  OccupancyMappingConfig mapping;
  mapping.resolution_m = options.map_resolution_m;
  Result<OccupancyGrid> map = build_occupancy_grid(posed, mapping);
  if (!map.ok()) return make_error(spec.corrected.string() + ": " + map.error());
  data.map = std::move(map).value();
  data.map_build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  CarmenReadOptions read;
  read.max_scans = options.max_scans;
  Result<CarmenLog> raw = read_carmen_log(spec.raw, read);
  if (!raw.ok()) return make_error(raw.error());
  data.log = std::move(raw).value();
  if (data.log.scans.empty()) return make_error(spec.raw.string() + ": no scans");
  data.odometry_deltas = odometry_deltas(data.log);

  Result<Trajectory> reference = read_reference_poses(spec.reference);
  if (!reference.ok()) return make_error(reference.error());
  Result<std::vector<Relation>> relations = read_relations(spec.relations);
  if (!relations.ok()) return make_error(relations.error());
  data.relations_total = relations->size();
  // Only the pairs whose two scans are in the log as read (a --quick slice).
  Trajectory scan_times;
  for (const LogScan& s : data.log.scans) scan_times.push_back({s.timestamp_s, Pose2()});
  std::sort(scan_times.begin(), scan_times.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });
  for (const Relation& r : *relations) {
    if (find_pose(scan_times, r.t1_s, 1e-5) && find_pose(scan_times, r.t2_s, 1e-5)) {
      data.relations.push_back(r);
    }
  }

  // Reference for every scan: nearest referenced scan by index, moved by odometry.
  const size_t n = data.log.scans.size();
  std::vector<std::optional<Pose2>> direct(n);
  std::vector<size_t> referenced_indices;
  for (size_t i = 0; i < n; ++i) {
    direct[i] = find_pose(*reference, data.log.scans[i].timestamp_s, 1e-5);
    if (direct[i]) referenced_indices.push_back(i);
  }
  if (referenced_indices.empty()) {
    return make_error(spec.reference.string() + ": no pose matches a scan of " + spec.raw.string());
  }
  data.reference.resize(n);
  data.referenced.assign(n, false);
  data.reference_gap_m.assign(n, 0.0);
  size_t k = 0;  // referenced_indices[k] is the last one <= i, or the first
  for (size_t i = 0; i < n; ++i) {
    while (k + 1 < referenced_indices.size() && referenced_indices[k + 1] <= i) ++k;
    size_t j = referenced_indices[k];
    if (j <= i && k + 1 < referenced_indices.size() && referenced_indices[k + 1] - i < i - j) {
      j = referenced_indices[k + 1];
    }
    const Pose2 motion = Pose2::between(data.log.scans[j].odometry, data.log.scans[i].odometry);
    data.reference[i] = *direct[j] * motion;
    data.referenced[i] = direct[i].has_value();
    data.reference_gap_m[i] = motion.translation_norm();
  }
  return data;
}

}  // namespace psoloc
