// Fuzzes one Localize stream message on untrusted bytes: parse a
// v1::LocalizeRequest and check it as server/handlers/localize_reactor.cc does
// (finite timestamp, limits, scan and odometry from_proto), then select the wall
// points as the localizer would. Promises checked: never crash or throw; an
// accepted scan passes the core's validate() and keeps every beam; selected
// points are finite.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/scan/beam_selection.h"
#include "core/scan/scan.h"
#include "psoloc/v1/session_service.pb.h"
#include "server/convert/pose_convert.h"
#include "server/convert/scan_convert.h"
#include "server/handlers/limits.h"
#include "tests/fuzz/fuzz_check.h"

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
