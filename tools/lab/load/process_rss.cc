#include "tools/lab/load/process_rss.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>

namespace psoloc {

Result<uint64_t> parse_vm_rss_kib(std::string_view status_text) {
  constexpr std::string_view kKey = "VmRSS:";
  size_t at = 0;
  while (at < status_text.size()) {
    const size_t end = std::min(status_text.find('\n', at), status_text.size());
    std::string_view line = status_text.substr(at, end - at);
    at = end + 1;
    if (line.substr(0, kKey.size()) != kKey) continue;
    line.remove_prefix(kKey.size());
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) {
      line.remove_prefix(1);
    }
    uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), value);
    if (ec != std::errc() || ptr == line.data()) {
      return make_error("VmRSS: '" + std::string(line) + "' is not a number");
    }
    std::string_view unit(ptr, static_cast<size_t>(line.data() + line.size() - ptr));
    while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) {
      unit.remove_prefix(1);
    }
    if (unit.substr(0, 2) != "kB") {
      return make_error("VmRSS: unit is '" + std::string(unit) + "', expected kB");
    }
    return value;
  }
  return make_error("VmRSS: no such line");
}

Result<uint64_t> read_rss_kib(pid_t pid) {
  const std::string path =
      pid == 0 ? std::string("/proc/self/status") : "/proc/" + std::to_string(pid) + "/status";
  std::ifstream in(path);
  if (!in) return make_error(path + ": cannot read (is the process running?)");
  std::ostringstream text;
  text << in.rdbuf();
  Result<uint64_t> rss = parse_vm_rss_kib(text.str());
  if (!rss.ok()) return make_error(path + ": " + rss.error());
  return rss;
}

}  // namespace psoloc
