#include "tools/lab/load/bench_flags.h"

#include "core/sim/bundled_workspace.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {

void add_net_bench_flags(CLI::App& command, NetBenchFlags& flags) {
  add_server_options(command, flags.connection);
  flags.server_option = command.get_option("--server");
  flags.server_option->description(
      "Server address host:port; without it a server is started in this process");
  command.add_option("--threads", flags.in_process.threads,
                     "Worker threads of the in-process server (0 = one per core)");
  add_config_options(command, flags.config);
}

std::unique_ptr<BenchTarget> open_bench_target(const NetBenchFlags& flags, const Map* map) {
  const Map bundled = map == nullptr ? Map(bundled_workspace()) : Map();
  const Map& uploaded = map == nullptr ? bundled : *map;
  Result<std::unique_ptr<BenchTarget>> target =
      flags.server_option != nullptr && flags.server_option->count() > 0
          ? BenchTarget::attach(connect_client(flags.connection), uploaded)
          : BenchTarget::start_in_process(flags.in_process, uploaded);
  if (!target.ok()) throw CommandError(target.error());
  return std::move(*target);
}

std::string describe(const BenchTarget& target) {
  if (!target.in_process()) return "server " + target.address();
  return "in-process server " + target.address() + " (" + std::to_string(target.server_threads()) +
         " worker threads)";
}

}  // namespace psoloc
