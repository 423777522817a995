// psoloc: maps, sessions, simulation, localization (offline or through a server),
// evaluation and rendering, from one command line tool. The experiments live in
// psoloc-lab (tools/lab/).

#include <CLI/CLI.hpp>

#include <cstdio>

#include "tools/psoloc/commands/commands.h"
#include "tools/psoloc/run/command_error.h"

int main(int argc, char** argv) {
  CLI::App app{"psoloc: PSO-ALM global 2D LIDAR localization"};
  app.require_subcommand(1);
  psoloc::add_localize_command(app);
  psoloc::add_simulate_command(app);
  psoloc::add_map_command(app);
  psoloc::add_map_build_command(app);  // after add_map_command: joins its `map` group
  psoloc::add_session_command(app);
  psoloc::add_session_watch_command(app);  // after add_session_command: joins its group
  psoloc::add_eval_command(app);
  psoloc::add_render_command(app);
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
