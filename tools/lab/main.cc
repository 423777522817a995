// psoloc-lab: the experiments behind docs/results/ and docs/reliability.md: the
// paper's tables, the real logs, loopback latency, load and soak.

#include <CLI/CLI.hpp>

#include <cstdio>

#include "psoloc/build_info.h"
#include "tools/lab/commands/bench_group.h"
#include "tools/psoloc/run/command_error.h"

int main(int argc, char** argv) {
  CLI::App app{"psoloc-lab: psoloc's experiments and benchmarks"};
  app.require_subcommand(1);
  app.set_version_flag("--version", psoloc::build_info::version_line("psoloc-lab"));
  psoloc::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const psoloc::CommandError& e) {
    std::fprintf(stderr, "psoloc-lab: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "psoloc-lab: %s\n", e.what());
    return 1;
  }
  return 0;
}
