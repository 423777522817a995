#include "tools/lab/real/real_dataset.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/io/log_posed_scans.h"
#include "core/mapping/occupancy_mapping.h"
#include "tools/lab/real/reference_blend.h"

namespace psoloc {

RealDatasetSpec real_dataset_spec(const std::filesystem::path& data_dir, const std::string& name) {
  RealDatasetSpec spec;
  spec.name = name;
  // The GMapping-corrected logs name two of the benchmark's logs differently.
  std::string corrected = name;
  if (name == "fr079") corrected = "freiburg-079";
  if (name == "mit-csail") corrected = "csail";
  spec.corrected = data_dir / "stachniss_gfs_corrected" / (corrected + "-corrected.log.gz");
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
  const std::vector<PosedScan> posed = posed_scans(*corrected);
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

  // Reference for every scan (reference_blend.h).
  const size_t n = data.log.scans.size();
  std::vector<std::optional<Pose2>> direct(n);
  std::vector<Pose2> odometry(n);
  for (size_t i = 0; i < n; ++i) {
    direct[i] = find_pose(*reference, data.log.scans[i].timestamp_s, 1e-5);
    odometry[i] = data.log.scans[i].odometry;
  }
  Result<BlendedReference> blended = blend_reference(direct, odometry);
  if (!blended.ok()) return make_error(spec.reference.string() + ": " + blended.error());
  data.reference = std::move(blended->pose);
  data.reference_spread_m = std::move(blended->spread_m);
  data.reference_spread_rad = std::move(blended->spread_rad);
  data.referenced.assign(n, false);
  for (size_t i = 0; i < n; ++i) data.referenced[i] = direct[i].has_value();
  Result<ReferenceFit> fit =
      check_reference_fit(data.map, data.log, data.reference, kReferenceTolerance.rotation_rad);
  if (!fit.ok()) return make_error(spec.reference.string() + ": " + fit.error());
  data.reference_fit = std::move(fit).value();
  return data;
}

bool reference_trusted(const RealDataset& data, size_t i, const PoseTolerance& tolerance) {
  return data.reference_spread_m[i] <= 0.5 * tolerance.translation_m &&
         data.reference_spread_rad[i] <= 0.5 * tolerance.rotation_rad &&
         !data.reference_fit.contradicted[i];
}

}  // namespace psoloc
