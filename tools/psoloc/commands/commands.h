#pragma once

// The subcommands of `psoloc`. Each add_*_command registers one CLI11 subcommand
// (with its options and callback) on the top-level app; main.cc calls them all.

namespace CLI {
class App;
}

namespace psoloc {

void add_localize_command(CLI::App& app);  // offline: map + log -> verified poses
void add_simulate_command(CLI::App& app);  // the paper's simulator -> CARMEN log + map
void add_eval_command(CLI::App& app);      // TUM trajectory vs reference poses / relations
// `map build` (grid or walls from a log with known poses). Joins the `map` group
// when add_map_command already made it, else creates it: call it after add_map_command.
void add_map_build_command(CLI::App& app);
void add_bench_command(CLI::App& app);   // bench group: bench paper (+ later latency, ...)
void add_render_command(CLI::App& app);  // map + scan + truth/estimate -> SVG
#ifdef PSOLOC_WITH_NETWORK
void add_map_command(CLI::App& app);      // map put|get|ls|rm on a server
void add_session_command(CLI::App& app);  // session create|ls|show|close
void add_replay_command(CLI::App& app);   // stream a log through a server session
#endif

}  // namespace psoloc
