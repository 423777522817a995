// The SDK and the server check a scan with the same rules (rules/scan_rules.h): the same
// hostile scans go through the SDK's own check and, as the SDK would put them on the
// wire, through a real server's Localize stream. Both must accept or refuse each one,
// with the same words naming the same field; the server's refusal is a per-scan
// STATUS_REJECTED and the stream goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "client/src/proto_convert.h"
#include "tests/client/client_test_support.h"

namespace psoloc {
namespace {

using testing::sdk_scan;

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct Hostile {
  const char* label;
  std::function<void(client::Scan&, client::OdometryDelta&)> mutate;
  bool accepted;  // what both sides must say
};

std::vector<Hostile> hostile_inputs() {
  const double dnan = std::nan("");
  const double dinf = std::numeric_limits<double>::infinity();
  using S = client::Scan;
  using O = client::OdometryDelta;
  return {
      {"NaN reading", [](S& s, O&) { s.lasers[0].ranges_m[3] = kNan; }, true},
      {"+inf reading", [](S& s, O&) { s.lasers[0].ranges_m[0] = kInf; }, true},
      {"-inf reading", [](S& s, O&) { s.lasers[0].ranges_m[7] = -kInf; }, true},
      {"zero reading", [](S& s, O&) { s.lasers[0].ranges_m[1] = 0.0F; }, true},
      {"negative reading", [](S& s, O&) { s.lasers[0].ranges_m[3] = -1.0F; }, false},
      {"negative reading, second laser",
       [](S& s, O&) {
         s.lasers.push_back(s.lasers[0]);
         s.lasers[1].ranges_m[5] = -0.25F;
       },
       false},
      {"no lasers", [](S& s, O&) { s.lasers.clear(); }, false},
      {"no readings", [](S& s, O&) { s.lasers[0].ranges_m.clear(); }, false},
      {"range_max beyond the ceiling", [](S& s, O&) { s.lasers[0].range_max_m = 2.0e5; }, false},
      {"range_max at the ceiling", [](S& s, O&) { s.lasers[0].range_max_m = 1.0e5; }, true},
      {"range_max inf", [=](S& s, O&) { s.lasers[0].range_max_m = dinf; }, false},
      {"range_max NaN", [=](S& s, O&) { s.lasers[0].range_max_m = dnan; }, false},
      {"range_max below range_min", [](S& s, O&) { s.lasers[0].range_max_m = 0.05; }, false},
      {"negative range_min", [](S& s, O&) { s.lasers[0].range_min_m = -0.1; }, false},
      {"mount 150 m away", [](S& s, O&) { s.lasers[0].mount.x = 150.0; }, false},
      {"mount 99 m away", [](S& s, O&) { s.lasers[0].mount.y = 99.0; }, true},
      {"mount theta NaN", [=](S& s, O&) { s.lasers[0].mount.theta = dnan; }, false},
      {"mount y inf", [=](S& s, O&) { s.lasers[0].mount.y = dinf; }, false},
      {"huge angle_min", [](S& s, O&) { s.lasers[0].angle_min_rad = 1.0e6; }, false},
      {"angle_min NaN", [=](S& s, O&) { s.lasers[0].angle_min_rad = dnan; }, false},
      {"zero increment", [](S& s, O&) { s.lasers[0].angle_increment_rad = 0.0; }, false},
      {"negative increment", [](S& s, O&) { s.lasers[0].angle_increment_rad = -0.1; }, false},
      {"increment over a turn", [](S& s, O&) { s.lasers[0].angle_increment_rad = 7.0; }, false},
      {"timestamp NaN", [=](S& s, O&) { s.timestamp_s = dnan; }, false},
      {"timestamp -inf", [=](S& s, O&) { s.timestamp_s = -dinf; }, false},
      {"odometry dx NaN", [=](S&, O& o) { o.dx_m = dnan; }, false},
      {"odometry dtheta inf", [=](S&, O& o) { o.dtheta_rad = dinf; }, false},
      {"bad scan and bad odometry: the scan is named",
       [=](S& s, O& o) {
         s.lasers[0].range_min_m = -1.0;
         o.dy_m = dnan;
       },
       false},
  };
}

// The SDK's verdict: "" when send() would queue the scan, else its message.
std::string sdk_verdict(const client::Scan& scan, const client::OdometryDelta& odometry) {
  if (client::Status s = client::validate(scan); !s.ok()) return s.message;
  if (client::Status s = client::validate(odometry); !s.ok()) return s.message;
  return "";
}

TEST(ScanRulesAgreement, TheSdkAndTheServerAcceptAndRefuseTheSameScansNamingTheSameField) {
  ServerOptions options;  // a fake localizer: the rules are what is tested
  options.localizer_factory = testing::fake_factory(std::make_shared<testing::FakeLog>());
  testing::ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  const std::string id = h.create_session("room");
  ASSERT_FALSE(id.empty());

  grpc::ClientContext context;
  auto stream = h.sessions().Localize(&context);
  uint64_t sequence = 0;
  for (const Hostile& c : hostile_inputs()) {
    client::Scan scan = sdk_scan(static_cast<double>(sequence + 1));
    client::OdometryDelta odometry{0.01, 0.0, 0.0};
    c.mutate(scan, odometry);
    const std::string sdk = sdk_verdict(scan, odometry);
    EXPECT_EQ(sdk.empty(), c.accepted) << c.label << ": the SDK says '" << sdk << "'";

    // As the SDK's send() would put it on the wire, bypassing its check.
    v1::LocalizeRequest request;
    if (sequence == 0) request.set_session_id(id);
    request.set_sequence(++sequence);
    request.set_timestamp(scan.timestamp_s);
    client::to_proto(scan, request.mutable_scan());
    client::to_proto(odometry, request.mutable_odometry());
    ASSERT_TRUE(stream->Write(request)) << c.label << ": the stream ended";
    v1::PoseEstimate estimate;
    ASSERT_TRUE(stream->Read(&estimate)) << c.label << ": the stream ended";
    ASSERT_EQ(estimate.sequence(), sequence) << c.label;
    const std::string server =
        estimate.status() == v1::STATUS_REJECTED ? estimate.rejection() : std::string();
    if (estimate.status() == v1::STATUS_REJECTED) {
      EXPECT_FALSE(server.empty()) << c.label << ": a rejection without a reason";
    }
    EXPECT_EQ(server, sdk) << c.label;
  }
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
}

// The SDK surfaces a server-side rejection as an estimate, and the session goes on:
// here the server's size limit, which the SDK cannot know.
TEST(ScanRulesAgreement, ARejectedScanReachesTheUserAndTheSessionGoesOn) {
  ServerOptions options;
  options.localizer_factory = testing::fake_factory(std::make_shared<testing::FakeLog>());
  options.limits.max_beams_per_scan = 16;
  testing::ServerHarness h(options);
  ASSERT_TRUE(h.ok()) << h.error();
  ASSERT_TRUE(h.put_map(testing::room_map("room")).ok());
  const std::unique_ptr<client::Client> c = testing::make_client(h.server().address());
  ASSERT_NE(c, nullptr);
  client::StatusOr<std::unique_ptr<client::Session>> session =
      c->start_session("room", client::SessionConfig{}, testing::fast_backoff_options());
  ASSERT_TRUE(session.ok()) << session.status().to_string();
  client::Session& s = **session;

  client::StatusOr<uint64_t> big = s.send(sdk_scan(1.0, 32), {});
  ASSERT_TRUE(big.ok()) << big.status().to_string();
  client::StatusOr<client::PoseEstimate> rejected = s.next_pose(std::chrono::seconds(20));
  ASSERT_TRUE(rejected.ok()) << rejected.status().to_string();
  EXPECT_EQ(rejected->sequence, *big);
  EXPECT_EQ(rejected->status, client::LocalizationStatus::kRejected);
  EXPECT_EQ(rejected->rejection, "scan has 32 beams, the server allows 16");
  EXPECT_EQ(client::to_string(rejected->status), "rejected");

  client::StatusOr<uint64_t> good = s.send(sdk_scan(2.0, 8), {0.05, 0.0, 0.0});
  ASSERT_TRUE(good.ok()) << good.status().to_string();
  client::StatusOr<client::PoseEstimate> next = s.next_pose(std::chrono::seconds(20));
  ASSERT_TRUE(next.ok()) << next.status().to_string();
  EXPECT_EQ(next->sequence, *good);
  EXPECT_EQ(next->status, client::LocalizationStatus::kLocalized);
  EXPECT_NE(s.state(), client::SessionState::kFailed);
  EXPECT_TRUE(s.failure().ok());
}

}  // namespace
}  // namespace psoloc
