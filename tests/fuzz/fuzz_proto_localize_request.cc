// Fuzzes one Localize stream message on untrusted bytes: parse a
// v1::LocalizeRequest and check it as server/handlers/localize_reactor.cc does
// (finite timestamp, limits, scan and odometry from_proto), then select the wall
// points as the localizer would. Promises checked: never crash or throw; an
// accepted scan passes the core's validate() and keeps every beam; the SDK's own
// check (client/src/proto_convert.h) of the same scan and odometry gives the same
// verdict with the same message (one set of rules, rules/scan_rules.h); selected
// points are finite.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "client/src/proto_convert.h"
#include "core/scan/beam_selection.h"
#include "core/scan/scan.h"
#include "psoloc/v1/session_service.pb.h"
#include "server/handlers/limits.h"
#include "tests/fuzz/fuzz_check.h"
#include "wire/pose_convert.h"
#include "wire/scan_convert.h"

namespace {

// The scan as an SDK user would have built it.
psoloc::client::Scan sdk_scan(const psoloc::v1::Scan& in, double timestamp_s) {
  psoloc::client::Scan out;
  out.timestamp_s = timestamp_s;
  for (const psoloc::v1::Laser& l : in.lasers()) {
    psoloc::client::Laser laser;
    laser.mount = {l.mount().x(), l.mount().y(), l.mount().theta()};
    laser.angle_min_rad = l.angle_min();
    laser.angle_increment_rad = l.angle_increment();
    laser.range_min_m = l.range_min();
    laser.range_max_m = l.range_max();
    laser.ranges_m.assign(l.ranges().begin(), l.ranges().end());
    out.lasers.push_back(std::move(laser));
  }
  return out;
}

}  // namespace

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  v1::LocalizeRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  if (!std::isfinite(request.timestamp())) return 0;
  if (!check_scan_limits(request.scan(), ServerLimits{}, "scan").ok()) return 0;
  const size_t beams = beam_count(request.scan());
  Result<Scan> scan = from_proto(request.scan(), request.timestamp());
  Result<Pose2> delta = from_proto(request.odometry(), "odometry");
  if (!delta.ok()) FUZZ_CHECK(!delta.error().empty(), "empty error message");
  {
    const std::string server = !scan.ok() ? scan.error() : !delta.ok() ? delta.error() : "";
    const client::Scan user_scan = sdk_scan(request.scan(), request.timestamp());
    const client::OdometryDelta user_odometry{request.odometry().dx(), request.odometry().dy(),
                                              request.odometry().dtheta()};
    client::Status sdk = client::validate(user_scan);
    if (sdk.ok()) sdk = client::validate(user_odometry);
    FUZZ_CHECK(sdk.message == server,
               "the SDK says '" + sdk.message + "', the server '" + server + "'");
  }
  if (!scan.ok()) {
    FUZZ_CHECK(!scan.error().empty(), "empty error message");
    return 0;
  }
  const Status valid = validate(*scan);
  FUZZ_CHECK(valid.ok(), "accepted scan fails validate(): " + valid.error());
  size_t kept = 0;
  for (const Laser& laser : scan->lasers) kept += laser.ranges_m.size();
  FUZZ_CHECK(kept == beams, "beam count changed in conversion");

  // The selection settings come from the input too (a few bytes of the sequence).
  BeamSelection selection;
  selection.central_beams = static_cast<int>(request.sequence() & 0xff);
  selection.max_beams_per_laser = static_cast<int>((request.sequence() >> 8) & 0xff);
  selection.max_usable_range_m = static_cast<double>((request.sequence() >> 16) & 0xff) * 0.1;
  for (const Eigen::Vector2f& p : select_wall_points(*scan, selection)) {
    FUZZ_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()), "non-finite wall point");
  }
  return 0;
}
