// Uses the installed SDK without a server: composition, validation and a call that
// must fail cleanly with a status (nothing listens on port 1).
#include <cmath>
#include <cstdio>

#include "psoloc/client/client.h"
#include "psoloc/client/se2.h"

int main() {
  namespace pc = psoloc::client;
  const pc::OdometryDelta d =
      pc::compose(pc::OdometryDelta{1.0, 0.0, M_PI / 2}, pc::OdometryDelta{1.0, 0.0, 0.0});
  if (std::abs(d.dx_m - 1.0) > 1e-12 || std::abs(d.dy_m - 1.0) > 1e-12) {
    std::fprintf(stderr, "compose gave (%g, %g)\n", d.dx_m, d.dy_m);
    return 1;
  }
  pc::ClientOptions options;
  options.address = "127.0.0.1:1";
  options.call_deadline = std::chrono::milliseconds(500);
  auto client = pc::Client::create(options);
  if (!client.ok()) {
    std::fprintf(stderr, "create: %s\n", client.status().to_string().c_str());
    return 1;
  }
  auto maps = (*client)->list_maps();
  if (maps.ok()) {
    std::fprintf(stderr, "list_maps succeeded with no server\n");
    return 1;
  }
  std::printf("no server, as expected: %s\n", maps.status().to_string().c_str());
  return 0;
}
