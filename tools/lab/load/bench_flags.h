#pragma once

// What the network bench commands (bench latency, load, soak) share on the command
// line: the connection flags, an in-process server when --server is not given, and
// the localizer config flags.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "tools/lab/load/bench_target.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/server_options.h"

namespace psoloc {

struct NetBenchFlags {
  ConnectionOptions connection;
  InProcessServerParams in_process;
  ConfigOptions config;
  CLI::Option* server_option = nullptr;  // set by add_net_bench_flags
};

// --server (absent: an in-process server on 127.0.0.1:0), --token-file, --tls-ca,
// --timeout, --threads (in-process), --preset/--config/--optimizer/--no-alm/--seed.
void add_net_bench_flags(CLI::App& command, NetBenchFlags& flags);

// The target with `map` on it (null: the bundled workspace). Throws CommandError
// with a one-line cause.
std::unique_ptr<BenchTarget> open_bench_target(const NetBenchFlags& flags,
                                               const Map* map = nullptr);

// "in-process server 127.0.0.1:41234 (2 worker threads)" or "server 10.0.0.5:50051".
std::string describe(const BenchTarget& target);

}  // namespace psoloc
