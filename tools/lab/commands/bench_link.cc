// `psoloc-lab bench link`: one robot streaming over an impaired Wi-Fi-like link
// (delay and jitter, stalls, drop-outs) to a server, as the paper offloads
// (issue 13; tools/lab/link/link_bench.h has the machinery).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "tools/lab/commands/bench_group.h"
#include "tools/lab/link/link_bench.h"
#include "tools/lab/link/link_report.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/report/machine_load.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct LinkOptions {
  NetBenchFlags flags;
  bool quick = false;
  std::string out_dir;
};

void run(const LinkOptions& options, const std::string& command_line) {
  LinkBenchParams params = default_link_schedule(options.quick);
  params.config = resolve_config(options.flags.config);
  params.seed = options.flags.config.seed.value_or(1);
  std::unique_ptr<BenchTarget> target = open_bench_target(options.flags);
  params.map_name = target->map_name();
  std::printf(
      "bench link: a simulated robot for %.0f s through a proxy (%.0f +- %.0f ms after "
      "%.0f s, %zu faults), seed %llu, %s%s\n",
      params.run_s, params.delay.mean_ms, params.delay.jitter_ms, params.clean_s,
      params.faults.size(), static_cast<unsigned long long>(params.seed), describe(*target).c_str(),
      options.quick ? " [--quick: indicative only]" : "");
  Result<LinkBenchReport> report = run_link_bench(target->address(), params);
  if (!report.ok()) throw CommandError(report.error());
  std::printf("%s", link_fault_table(*report).c_str());
  std::printf("estimates %zu for %zu scans; latency clean %s\n", report->estimates,
              report->scans_sent, to_string(report->clean).c_str());
  std::printf("latency on the delayed link %s\n", to_string(report->impaired).c_str());
  if (!options.out_dir.empty()) {
    LinkReportContext context{command_line, machine_load_line("at the end of the run"),
                              options.quick};
    if (Status written = write_link_report(options.out_dir, params, *report, context);
        !written.ok()) {
      throw CommandError(written.error());
    }
    std::printf("wrote %s/report.md\n", options.out_dir.c_str());
  }
}

}  // namespace

void add_bench_link_subcommand(CLI::App& bench) {
  auto options = std::make_shared<LinkOptions>();
  CLI::App* command = bench.add_subcommand(
      "link", "One robot over a Wi-Fi-like link: delay + jitter, stalls, drop-outs");
  add_net_bench_flags(*command, options->flags);
  command->add_flag("--quick", options->quick, "A 34 s schedule with 4 faults (indicative)");
  command->add_option("--out", options->out_dir, "Write report.md and faults.csv here");
  command->callback([options] {
    std::string line = "psoloc-lab bench link";
    if (options->quick) line += " --quick";
    if (!options->out_dir.empty()) line += " --out " + options->out_dir;
    run(*options, line);
  });
}

}  // namespace psoloc
