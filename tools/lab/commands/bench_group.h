#pragma once

// The `psoloc-lab bench` command group. add_bench_command creates "bench" and
// calls every add_bench_*_subcommand below. To add a benchmark: declare its
// add_bench_<name>_subcommand here, define it in commands/bench_<name>.cc (its
// machinery in its own tools/lab/<name>/ library), and call it from
// add_bench_command in commands/bench.cc.

namespace CLI {
class App;
}

namespace psoloc {

void add_bench_command(CLI::App& app);  // the group, with every subcommand below

void add_bench_paper_subcommand(CLI::App& bench);      // the paper's experiments side by side
void add_bench_real_subcommand(CLI::App& bench);       // real logs: tracking + global (real/)
void add_bench_integrity_subcommand(CLI::App& bench);  // wrong verified poses, NEES (integrity/)
void add_bench_latency_subcommand(CLI::App& bench);    // loopback latency vs offline compute
void add_bench_load_subcommand(CLI::App& bench);       // N robots at 6.25 Hz; --ramp: the knee
void add_bench_soak_subcommand(CLI::App& bench);       // long run: RSS flat, nothing lost
void add_bench_sessions_subcommand(CLI::App& bench);   // N open sessions: RSS, CreateSession
void add_bench_link_subcommand(CLI::App& bench);       // one robot over an impaired link (link/)
void add_bench_walls_subcommand(CLI::App& bench);      // wall maps from data vs grids (walls/)

}  // namespace psoloc
