// Fuzzes the PutMap path on untrusted bytes: parse a v1::Map, run the server's
// limit check, then from_proto, as server/handlers/put_map.cc does. Promises
// checked: never crash or throw; an accepted map passes the core's validate();
// to_proto -> from_proto -> to_proto is a fixed point.

#include <google/protobuf/util/message_differencer.h>

#include <cstddef>
#include <cstdint>

#include "core/map/map.h"
#include "psoloc/v1/map_service.pb.h"
#include "server/handlers/limits.h"
#include "tests/fuzz/fuzz_check.h"
#include "wire/map_convert.h"

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  v1::Map request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  (void)map_size(request);
  (void)map_info(request);
  if (!check_map_limits(request, ServerLimits{}).ok()) return 0;
  Result<Map> map = from_proto(request);
  if (!map.ok()) {
    FUZZ_CHECK(!map.error().empty(), "empty error message");
    return 0;
  }
  const Status valid = validate(*map);
  FUZZ_CHECK(valid.ok(), "accepted map fails validate(): " + valid.error());

  const v1::Map wire = to_proto(*map, request.name());
  Result<Map> again = from_proto(wire);
  FUZZ_CHECK(again.ok(), "to_proto output is rejected: " + again.error());
  const v1::Map wire_again = to_proto(*again, request.name());
  FUZZ_CHECK(google::protobuf::util::MessageDifferencer::Equals(wire, wire_again),
             "map round trip is not a fixed point");
  return 0;
}
