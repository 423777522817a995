// RemoteLocalizer: `psoloc localize --server`'s Localizer over a real in-process server. The
// same log through run_log() gives the same poses as the in-process core.
#include "remote/remote_localizer.h"

#include <gtest/gtest.h>

#include <memory>

#include "core/io/carmen_log.h"
#include "core/localize/make_localizer.h"
#include "core/sim/simulation.h"
#include "remote/client_map.h"
#include "server/psoloc_server.h"
#include "tests/support/pose_matchers.h"
#include "tools/psoloc/run/log_run.h"
#include "wire/config_convert.h"
#include "wire/map_convert.h"

namespace psoloc {
namespace {

using psoloc::testing::PoseNear;

class RemoteLocalizerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.threads = 2;
    Result<int> port = server_.start(options);
    ASSERT_TRUE(port.ok()) << port.error();
    client::ClientOptions client_options;
    client_options.address = server_.address();
    auto c = client::Client::create(client_options);
    ASSERT_TRUE(c.ok()) << c.status().to_string();
    client_ = std::move(*c);
    const Map map = bundled_workspace();
    ASSERT_TRUE(client_->put_map(to_client(map, "lab")).ok());
  }

  // The paper's path with interpolated steps, LIDAR and corner noise: scans where
  // ALM has real work, small enough for a unit test.
  static CarmenLog simulated_log() {
    SimulationConfig config;
    config.steps_between = 1;
    config.pcl_percent = 1.0;
    config.pcc_percent = 1.0;
    config.seed = 11;
    Result<SimulationResult> sim = run_simulation(config);
    EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.error());
    return sim.ok() ? sim->log : CarmenLog{};
  }

  static LocalizerConfig test_config() {
    LocalizerConfig config = default_preset();
    config.seed = 42;
    return config;
  }

  PsolocServer server_;
  std::unique_ptr<client::Client> client_;
};

TEST_F(RemoteLocalizerTest, StreamedLogGivesTheSamePosesAsOffline) {
  const CarmenLog log = simulated_log();
  ASSERT_GE(log.scans.size(), 10U);
  const LocalizerConfig config = test_config();

  Result<std::unique_ptr<Localizer>> offline = make_localizer(Map(bundled_workspace()), config);
  ASSERT_TRUE(offline.ok()) << offline.error();
  const LogRun expected = run_log(**offline, log);

  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "lab", config);
  ASSERT_TRUE(remote.ok()) << remote.error();
  const LogRun actual = run_log(**remote, log);
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();

  ASSERT_EQ(actual.outcomes.size(), expected.outcomes.size());
  int localized = 0;
  for (size_t i = 0; i < expected.outcomes.size(); ++i) {
    const LocalizationResult& e = expected.outcomes[i].result;
    const LocalizationResult& a = actual.outcomes[i].result;
    SCOPED_TRACE("scan " + std::to_string(i));
    EXPECT_EQ(a.status, e.status);
    EXPECT_EQ(a.has_pose, e.has_pose);
    if (e.has_pose) {
      EXPECT_THAT(a.pose, PoseNear(e.pose, 1e-9, 1e-9));
    }
    EXPECT_NEAR(a.fitness, e.fitness, 1e-9);
    EXPECT_EQ(a.repeats, e.repeats);
    EXPECT_EQ(a.evaluations, e.evaluations);
    EXPECT_EQ(a.anchor.has_value(), e.anchor.has_value());
    // The covariance and the hypotheses travel too (the CSV's sigmas and counts).
    ASSERT_EQ(a.covariance.has_value(), e.covariance.has_value());
    if (e.covariance) {
      EXPECT_TRUE(a.covariance->isApprox(*e.covariance, 1e-12));
    }
    ASSERT_EQ(a.hypotheses.size(), e.hypotheses.size());
    for (size_t k = 0; k < e.hypotheses.size(); ++k) {
      EXPECT_THAT(a.hypotheses[k].pose, PoseNear(e.hypotheses[k].pose, 1e-9, 1e-9));
      EXPECT_EQ(a.hypotheses[k].covariance, e.hypotheses[k].covariance);
      EXPECT_EQ(a.hypotheses[k].share, e.hypotheses[k].share);
    }
    if (e.status == LocalizationStatus::kLocalized) ++localized;
  }
  // The comparison is only meaningful if the run localizes at all.
  EXPECT_GT(localized, 0);
  // Lockstep: one scan in flight at a time, so neither side coalesced anything.
  EXPECT_EQ((*remote)->stats().coalesced, 0U);
  EXPECT_EQ((*remote)->stats().answered, log.scans.size());
}

TEST_F(RemoteLocalizerTest, APoseHintGivesTheSamePosesAsOffline) {
  // set_pose_hint through the server (SetPoseHint) is the core's: the same hint at
  // the same scan gives the same estimates after it.
  SimulationConfig sim;
  sim.steps_between = 4;  // ~40 scans: enough on both sides of the hint
  sim.pcl_percent = 1.0;
  sim.seed = 11;
  Result<SimulationResult> simulated = run_simulation(sim);
  ASSERT_TRUE(simulated.ok()) << simulated.error();
  const CarmenLog& log = simulated->log;
  ASSERT_GE(log.scans.size(), 20U);
  const LocalizerConfig config = test_config();
  Result<std::unique_ptr<Localizer>> offline = make_localizer(Map(bundled_workspace()), config);
  ASSERT_TRUE(offline.ok()) << offline.error();
  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "lab", config);
  ASSERT_TRUE(remote.ok()) << remote.error();
  const std::vector<Pose2> deltas = odometry_deltas(log);
  const size_t hint_at = log.scans.size() / 2;
  PoseCovariance covariance = PoseCovariance::Zero();
  covariance.diagonal() << 0.25, 0.25, 0.0685;
  int localized_after = 0;
  for (size_t i = 0; i < log.scans.size(); ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    if (i == hint_at) {
      const Pose2 hint = log.scans[i].true_pose.value_or(Pose2(1.0, 1.0, 0.0));
      ASSERT_TRUE((*offline)->set_pose_hint(hint, covariance).ok());
      const Status s = (*remote)->set_pose_hint(hint, covariance);
      ASSERT_TRUE(s.ok()) << s.error();
    }
    const LocalizationResult e = (*offline)->process(log.scans[i].scan, deltas[i]);
    const LocalizationResult a = (*remote)->process(log.scans[i].scan, deltas[i]);
    EXPECT_EQ(a.status, e.status);
    if (e.has_pose) {
      EXPECT_THAT(a.pose, PoseNear(e.pose, 1e-9, 1e-9));
    }
    if (i >= hint_at && e.status == LocalizationStatus::kLocalized) ++localized_after;
  }
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();
  EXPECT_GT(localized_after, 0);
  // A bad hint is refused with the core's message.
  const Status bad = (*remote)->set_pose_hint(Pose2(1.0, 1.0, 0.0), PoseCovariance::Zero());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("pose_hint.covariance"), std::string::npos) << bad.error();
}

TEST_F(RemoteLocalizerTest, UnknownMapIsAnErrorNamingIt) {
  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "nowhere", test_config());
  ASSERT_FALSE(remote.ok());
  EXPECT_NE(remote.error().find("nowhere"), std::string::npos) << remote.error();
  EXPECT_NE(remote.error().find("NOT_FOUND"), std::string::npos) << remote.error();
}

TEST_F(RemoteLocalizerTest, ServerLossSetsErrorAndProcessReturnsAtOnce) {
  RemoteLocalizerOptions options;
  options.backoff.initial_delay = std::chrono::milliseconds(5);
  options.backoff.max_delay = std::chrono::milliseconds(20);
  options.backoff.max_attempts = 2;
  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "lab", test_config(), options);
  ASSERT_TRUE(remote.ok()) << remote.error();
  const CarmenLog log = simulated_log();
  ASSERT_FALSE(log.scans.empty());
  LocalizationResult first = (*remote)->process(log.scans[0].scan, Pose2());
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();
  EXPECT_NE(first.status, LocalizationStatus::kLost);

  server_.shutdown();
  LocalizationResult lost = (*remote)->process(log.scans[1].scan, Pose2(0.1, 0.0, 0.0));
  EXPECT_EQ(lost.status, LocalizationStatus::kLost);
  EXPECT_FALSE(lost.has_pose);
  ASSERT_FALSE((*remote)->error().ok());
  EXPECT_NE((*remote)->error().error().find((*remote)->session_id()), std::string::npos);
  // Later calls fail fast with the same error.
  EXPECT_EQ((*remote)->process(log.scans[1].scan, Pose2()).status, LocalizationStatus::kLost);
}

// A scan the rules refuse is one REJECTED result naming the field (what --per-scan and
// the CSV print), not the end of the run.
TEST_F(RemoteLocalizerTest, ARefusedScanIsRejectedAndTheRunGoesOn) {
  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "lab", test_config());
  ASSERT_TRUE(remote.ok()) << remote.error();
  const CarmenLog log = simulated_log();
  ASSERT_GE(log.scans.size(), 2U);
  Scan bad = log.scans[0].scan;
  bad.lasers[0].ranges_m[2] = -1.0F;
  const LocalizationResult rejected = (*remote)->process(bad, Pose2());
  EXPECT_EQ(rejected.status, LocalizationStatus::kRejected);
  EXPECT_EQ(rejected.rejection,
            "scan.lasers[0].ranges[2] is -1, must be >= 0 (NaN or +-inf mean no return)");
  EXPECT_FALSE(rejected.has_pose);
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();

  const LocalizationResult next = (*remote)->process(log.scans[1].scan, Pose2());
  EXPECT_NE(next.status, LocalizationStatus::kRejected);
  EXPECT_NE(next.status, LocalizationStatus::kLost);
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();
}

TEST_F(RemoteLocalizerTest, ResetOpensAFreshSession) {
  Result<std::unique_ptr<RemoteLocalizer>> remote =
      RemoteLocalizer::create(*client_, "lab", test_config());
  ASSERT_TRUE(remote.ok()) << remote.error();
  const std::string before = (*remote)->session_id();
  (*remote)->reset();
  ASSERT_TRUE((*remote)->error().ok()) << (*remote)->error().error();
  EXPECT_NE((*remote)->session_id(), before);
  EXPECT_EQ(client_->get_session(before).status().code, client::StatusCode::kNotFound);
  EXPECT_TRUE(client_->get_session((*remote)->session_id()).ok());
}

}  // namespace
}  // namespace psoloc
