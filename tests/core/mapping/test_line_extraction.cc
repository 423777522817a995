#include "core/mapping/line_extraction.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/sim/bundled_workspace.h"
#include "core/sim/simulation.h"

namespace psoloc {
namespace {

std::vector<PosedScan> simulated_scans(double pcl_percent) {
  SimulationConfig config;
  config.layout = single270_lidar_layout();
  // The M-path never sees the right face of the box inset (x = 3.1 m, 0.35 m long);
  // two more stops beside it do.
  config.path = bundled_m_poses();
  config.path.push_back(Pose2(3.6, 0.8, 3.0));
  config.path.push_back(Pose2(3.5, 0.6, 3.1));
  config.steps_between = 5;
  config.pcl_percent = pcl_percent;
  config.seed = 7;
  Result<SimulationResult> sim = run_simulation(config);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
  std::vector<PosedScan> scans;
  for (const LogScan& s : sim->log.scans) scans.push_back({*s.true_pose, s.scan});
  return scans;
}

// Largest distance from a true corner to the nearest extracted one.
double worst_corner_error(const WallMap& truth, const WallMap& extracted) {
  double worst = 0.0;
  for (const Eigen::Vector2d& c : truth.corners()) {
    double best = 1e9;
    for (const Eigen::Vector2d& e : extracted.corners()) best = std::min(best, (c - e).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(LineExtraction, RecoversTheBundledWorkspaceCorners) {
  const WallMap truth = bundled_workspace();
  for (double pcl : {0.0, 1.0}) {
    Result<WallMap> map = extract_wall_map(simulated_scans(pcl), LineExtractionConfig{});
    ASSERT_TRUE(map.ok()) << map.error();
    ASSERT_EQ(map->polygons.size(), 1U) << "pcl " << pcl;
    EXPECT_EQ(map->polygons[0].size(), truth.polygons[0].size()) << "pcl " << pcl;
    EXPECT_TRUE(map->segments.empty()) << map->segments.size() << " free segments, pcl " << pcl;
    const double error = worst_corner_error(truth, *map);
    std::printf("pcl %.0f %%: worst corner error %.4f m over %zu corners\n", pcl, error,
                truth.corners().size());
    EXPECT_LT(error, pcl == 0.0 ? 0.02 : 0.04);
  }
}

TEST(LineExtraction, SameSeedSameMap) {
  const std::vector<PosedScan> scans = simulated_scans(1.0);
  Result<WallMap> a = extract_wall_map(scans, LineExtractionConfig{});
  Result<WallMap> b = extract_wall_map(scans, LineExtractionConfig{});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->corners().size(), b->corners().size());
  for (size_t i = 0; i < a->corners().size(); ++i) EXPECT_EQ(a->corners()[i], b->corners()[i]);
}

TEST(LineExtraction, MergesCollinearPieces) {
  const std::vector<Segment> pieces = {
      {{0.0, 0.0}, {1.0, 0.0}}, {{1.1, 0.01}, {2.0, 0.0}}, {{0.0, 1.0}, {0.0, 2.0}}};
  const std::vector<Segment> merged = merge_collinear_segments(pieces, LineExtractionConfig{});
  ASSERT_EQ(merged.size(), 2U);
  EXPECT_NEAR(merged[0].length(), 2.0, 0.01);
}

TEST(LineExtraction, CornersCloseASquare) {
  // Four walls that stop short of each other by 10 cm.
  const std::vector<Segment> walls = {{{0.1, 0.0}, {1.9, 0.0}},
                                      {{2.0, 0.1}, {2.0, 1.9}},
                                      {{1.9, 2.0}, {0.1, 2.0}},
                                      {{0.0, 1.9}, {0.0, 0.1}}};
  const WallMap map = build_wall_map(walls, LineExtractionConfig{});
  ASSERT_EQ(map.polygons.size(), 1U);
  ASSERT_EQ(map.polygons[0].size(), 4U);
  for (const Eigen::Vector2d& c : map.polygons[0]) {
    EXPECT_NEAR(std::abs(c.x() - 1.0), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(c.y() - 1.0), 1.0, 1e-9);
  }
}

TEST(LineExtraction, RejectsBadConfigAndEmptyInput) {
  LineExtractionConfig config;
  config.inlier_distance_m = -1.0;
  ASSERT_FALSE(validate(config).ok());
  EXPECT_NE(validate(config).error().find("walls.inlier_distance_m"), std::string::npos);
  EXPECT_FALSE(extract_wall_map({}, LineExtractionConfig{}).ok());
}

}  // namespace
}  // namespace psoloc
