// PoseEstimate -> SDK PoseEstimate: the covariance and the hypotheses arrive as sent.
#include "client/src/proto_convert.h"

#include <gtest/gtest.h>

namespace psoloc::client {
namespace {

void set_pose(v1::Pose2* pose, double x, double y, double theta) {
  pose->set_x(x);
  pose->set_y(y);
  pose->set_theta(theta);
}

TEST(EstimateConvert, CarriesTheCovarianceRowMajor) {
  v1::PoseEstimate wire;
  wire.set_status(v1::STATUS_LOCALIZED);
  set_pose(wire.mutable_pose(), 1.0, 2.0, 0.3);
  for (int i = 0; i < 9; ++i) wire.add_covariance(0.1 * (i + 1));
  const PoseEstimate estimate = from_proto(wire);
  ASSERT_TRUE(estimate.covariance.has_value());
  for (size_t i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ((*estimate.covariance)[i], 0.1 * (i + 1));
}

TEST(EstimateConvert, NoCovarianceUnlessNineValues) {
  v1::PoseEstimate wire;
  EXPECT_FALSE(from_proto(wire).covariance.has_value());
  for (int i = 0; i < 4; ++i) wire.add_covariance(1.0);
  EXPECT_FALSE(from_proto(wire).covariance.has_value());
}

TEST(EstimateConvert, CarriesEveryHypothesisInOrder) {
  v1::PoseEstimate wire;
  wire.set_status(v1::STATUS_AMBIGUOUS);
  for (int k = 0; k < 2; ++k) {
    v1::Hypothesis* h = wire.add_hypotheses();
    set_pose(h->mutable_pose(), 1.0 + k, -1.0 * k, 0.5 * k);
    for (int i = 0; i < 9; ++i) h->add_covariance(k + 0.01 * i);
    h->set_evidence(10.0 - k);
    h->set_share(k == 0 ? 0.6 : 0.4);
  }
  const PoseEstimate estimate = from_proto(wire);
  EXPECT_EQ(estimate.status, LocalizationStatus::kAmbiguous);
  ASSERT_EQ(estimate.hypotheses.size(), 2U);
  for (size_t k = 0; k < 2; ++k) {
    const PoseHypothesis& h = estimate.hypotheses[k];
    const double kd = static_cast<double>(k);
    EXPECT_DOUBLE_EQ(h.pose.x, 1.0 + kd);
    EXPECT_DOUBLE_EQ(h.pose.y, -kd);
    EXPECT_DOUBLE_EQ(h.pose.theta, 0.5 * kd);
    EXPECT_DOUBLE_EQ(h.covariance[4], kd + 0.04);
    EXPECT_DOUBLE_EQ(h.evidence, 10.0 - kd);
  }
  EXPECT_DOUBLE_EQ(estimate.hypotheses[1].share, 0.4);
}

}  // namespace
}  // namespace psoloc::client

namespace psoloc::client {
namespace {

// A wall map's free space reaches the wire and comes back (map put / get).
TEST(MapProtoConvert, WallMapFreeSpaceRoundTrips) {
  WallMap walls;
  walls.segments = {{{0, 0}, {1, 0}}};
  OccupancyGrid free;
  free.width = 2;
  free.height = 2;
  free.resolution_m = 0.05;
  free.origin = {-1, -1, 0};
  free.cells = {0, -1, -1, 0};
  walls.free_space = free;
  Map map;
  map.name = "lab";
  map.content = walls;
  v1::Map proto;
  to_proto(map, &proto);
  ASSERT_TRUE(proto.walls().has_free_space());
  EXPECT_EQ(proto.walls().free_space().width(), 2U);
  EXPECT_EQ(proto.walls().free_space().cells().size(), 4U);
  const Map back = from_proto(proto);
  const auto& w = std::get<WallMap>(back.content);
  ASSERT_TRUE(w.free_space.has_value());
  EXPECT_EQ(w.free_space->cells, free.cells);
  EXPECT_EQ(w.free_space->resolution_m, 0.05);
  // Without one, none on the wire.
  std::get<WallMap>(map.content).free_space.reset();
  to_proto(map, &proto);
  EXPECT_FALSE(proto.walls().has_free_space());
}

}  // namespace
}  // namespace psoloc::client
