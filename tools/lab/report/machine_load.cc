#include "tools/lab/report/machine_load.h"

#include <sys/utsname.h>

#include <fstream>
#include <thread>

#include "tools/lab/report/report_writer.h"

namespace psoloc {

std::string machine_load_line(const std::string& when) {
  utsname u{};
  uname(&u);
  double load[3] = {0, 0, 0};
  std::ifstream in("/proc/loadavg");
  in >> load[0] >> load[1] >> load[2];
  return std::string(u.machine) + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " hardware threads, load average " + when + fixed(load[0], 2) + " / " + fixed(load[1], 2) +
         " / " + fixed(load[2], 2) + " (1/5/15 min; shared machine)";
}

}  // namespace psoloc
