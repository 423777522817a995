// `psoloc-lab bench`: the benchmark command group; each benchmark is a subcommand
// (see bench_group.h for how to add one).

#include <CLI/CLI.hpp>

#include "tools/lab/commands/bench_group.h"

namespace psoloc {

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: reproduce the paper, measure speed");
  bench->require_subcommand(1);
  add_bench_paper_subcommand(*bench);
  add_bench_real_subcommand(*bench);
  add_bench_integrity_subcommand(*bench);
  add_bench_latency_subcommand(*bench);
  add_bench_load_subcommand(*bench);
  add_bench_soak_subcommand(*bench);
  add_bench_sessions_subcommand(*bench);
  add_bench_link_subcommand(*bench);
  add_bench_walls_subcommand(*bench);
}

}  // namespace psoloc
