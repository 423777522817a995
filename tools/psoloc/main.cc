// psoloc: maps, sessions, simulation, localization (offline or through a server),
// evaluation and rendering, from one command line tool. The experiments live in
// psoloc-lab (tools/lab/).

#include <CLI/CLI.hpp>

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "psoloc/build_info.h"
#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

// Only the command-line setup can throw outside the handlers below, and only on a
// programming error (a duplicate option name): that should terminate loudly.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  // Library warnings (a map_server key that is ignored, say) go to stderr as
  // "psoloc: warning: ...", never into a command's output on stdout.
  spdlog::set_default_logger(spdlog::stderr_logger_st("psoloc"));
  spdlog::set_pattern("psoloc: %l: %v");
  CLI::App app{"psoloc: PSO-ALM global 2D LIDAR localization"};
  app.require_subcommand(1);
  app.set_version_flag("--version", psoloc::build_info::version_line("psoloc"));
  psoloc::add_localize_command(app);
  psoloc::add_simulate_command(app);
  psoloc::add_map_command(app);
  psoloc::add_map_build_command(app);  // after add_map_command: joins its `map` group
  psoloc::add_session_command(app);
  psoloc::add_session_watch_command(app);  // after add_session_command: joins its group
  psoloc::add_eval_command(app);
  psoloc::add_render_command(app);
  psoloc::add_config_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const psoloc::CommandError& e) {
    std::fprintf(stderr, "psoloc: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "psoloc: %s\n", e.what());
    return 1;
  }
  return 0;
}
