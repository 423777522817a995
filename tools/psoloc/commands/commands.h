#pragma once

// The subcommands of `psoloc`. Each add_*_command registers one CLI11 subcommand
// (with its options and callback) on the top-level app; main.cc calls them all.
// The experiments (bench paper, real, latency, load, soak) are psoloc-lab's
// (tools/lab/commands/bench_group.h).

namespace CLI {
class App;
}

namespace psoloc {

// A recorded log against a map -> verified poses: offline, or with --server
// through a server session (same pipeline, same poses).
void add_localize_command(CLI::App& app);
void add_simulate_command(CLI::App& app);  // the paper's simulator -> CARMEN log + map
void add_eval_command(CLI::App& app);      // TUM trajectory vs reference poses / relations
void add_map_command(CLI::App& app);       // map put|get|ls|rm on a server
// `map build` (grid or walls from a log with known poses). Joins the `map` group
// when add_map_command already made it, else creates it: call it after add_map_command.
void add_map_build_command(CLI::App& app);
void add_session_command(CLI::App& app);  // session create|ls|show|close
// `session watch` (a live view). Joins the `session` group: call it after add_session_command.
void add_session_watch_command(CLI::App& app);
void add_render_command(CLI::App& app);  // map + scan + truth/estimate -> SVG
void add_config_command(CLI::App& app);  // config schema|dump

}  // namespace psoloc
