// `psoloc bench`: the benchmark command group; each benchmark is a subcommand
// (see tools/psoloc/bench/bench_group.h for how to add one).

#include <CLI/CLI.hpp>

#include "tools/psoloc/bench/bench_group.h"
#include "tools/psoloc/commands/commands.h"

namespace psoloc {

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: reproduce the paper, measure speed");
  bench->require_subcommand(1);
  add_bench_paper_subcommand(*bench);
  add_bench_real_subcommand(*bench);
#ifdef PSOLOC_WITH_NETWORK
  add_bench_latency_subcommand(*bench);
  add_bench_load_subcommand(*bench);
  add_bench_soak_subcommand(*bench);
#endif
  // Add further bench subcommands here (bench latency, bench load, bench real).
}

}  // namespace psoloc
