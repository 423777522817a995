// Fuzzes the CreateSession config path on untrusted bytes: parse a
// v1::SessionConfig, convert it with from_proto, then run the server's limit
// check, as server/handlers/create_session.cc does. Promises checked: never crash or
// throw; an accepted config passes the core's validate(); to_proto -> from_proto
// -> to_proto is a fixed point (config_convert.h's round-trip guarantee).

#include <google/protobuf/util/message_differencer.h>

#include <cstddef>
#include <cstdint>

#include "core/config/config_validation.h"
#include "core/localize/localizer_config.h"
#include "psoloc/v1/session_service.pb.h"
#include "server/handlers/limits.h"
#include "tests/fuzz/fuzz_check.h"
#include "wire/config_convert.h"

// NOLINTNEXTLINE(readability-identifier-naming): the name libFuzzer calls.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace psoloc;  // NOLINT(google-build-using-namespace)
  v1::SessionConfig request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  Result<LocalizerConfig> config = from_proto(request);
  if (!config.ok()) {
    FUZZ_CHECK(!config.error().empty(), "empty error message");
    return 0;
  }
  if (!check_config_limits(*config, ServerLimits{}).ok()) return 0;
  const Status valid = validate(*config);
  FUZZ_CHECK(valid.ok(), "accepted config fails validate(): " + valid.error());

  const v1::SessionConfig wire = to_proto(*config);
  Result<LocalizerConfig> again = from_proto(wire);
  FUZZ_CHECK(again.ok(), "to_proto output is rejected: " + again.error());
  const v1::SessionConfig wire_again = to_proto(*again);
  FUZZ_CHECK(google::protobuf::util::MessageDifferencer::Equals(wire, wire_again),
             "config round trip is not a fixed point:\n" + wire.DebugString() + "---\n" +
                 wire_again.DebugString());
  return 0;
}
