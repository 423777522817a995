// `psoloc-lab bench soak`: sessions stream for a long time while the server's RSS is
// sampled; exits non-zero when RSS is not flat, on any error, or when a session's
// poses != sent - reported drops (issue 6; tools/lab/load/soak_run.h).

#include <CLI/CLI.hpp>

#include <sys/types.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "remote/client_config.h"
#include "tools/lab/commands/bench_group.h"
#include "tools/lab/load/bench_flags.h"
#include "tools/lab/load/soak_run.h"
#include "tools/psoloc/render/line_plot.h"
#include "tools/psoloc/render/plot_style.h"
#include "tools/psoloc/run/command_error.h"

namespace psoloc {
namespace {

struct SoakOptions {
  NetBenchFlags flags;
  size_t sessions = 50;
  double hz = 6.25;
  double duration_s = 600.0;
  double sample_s = 5.0;
  double rss_warmup_s = -1.0;  // < 0: min(60 s, a quarter of the duration)
  double rss_tolerance_percent = 10.0;
  int server_pid = 0;
  std::string out_path;
  std::string plot_path;
};

void write_csv(const SoakReport& report, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw CommandError("--out: cannot write '" + path + "'");
  out << "elapsed_s,rss_kib,sent,answered\n";
  for (const RssSample& s : report.samples) {
    out << s.elapsed_s << ',' << s.rss_kib << ',' << s.sent << ',' << s.answered << '\n';
  }
  if (!out) throw CommandError("--out: writing '" + path + "' failed");
}

// The RSS curve as a small SVG line chart (the render/ helpers).
void write_plot(const SoakReport& report, const SoakOptions& options, const std::string& path) {
  LinePlot plot;
  plot.title = "Soak: RSS, " + std::to_string(report.load.sessions) + " sessions";
  plot.x_label = "time since the start [s]";
  plot.y_label = "RSS [MiB]";
  PlotSeries rss{"VmRSS", kOkabeBlue, {}};
  for (const RssSample& s : report.samples) {
    rss.x.push_back(s.elapsed_s);
    rss.values.push_back(static_cast<double>(s.rss_kib) / 1024.0);
  }
  PlotSeries band{"", kOkabeVermillion, {}};
  if (report.rss.baseline_kib > 0) {
    const double base = static_cast<double>(report.rss.baseline_kib) / 1024.0;
    char label[64];
    std::snprintf(label, sizeof(label), "post-warm-up value + %.0f %%",
                  options.rss_tolerance_percent);
    band.label = label;
    band.x = rss.x;
    band.values.assign(report.samples.size(), base * (1.0 + options.rss_tolerance_percent / 100.0));
  }
  plot.series.push_back(std::move(rss));
  if (!band.values.empty()) plot.series.push_back(std::move(band));
  plot.width_px = 560.0;
  plot.height_px = 300.0;
  std::ofstream out(path);
  if (!out) throw CommandError("--plot: cannot write '" + path + "'");
  out << render_line_plot_svg(plot);
  if (!out) throw CommandError("--plot: writing '" + path + "' failed");
}

void run(const SoakOptions& options) {
  std::unique_ptr<BenchTarget> target;
  NetBenchFlags flags = options.flags;
  flags.in_process.max_sessions = std::max(flags.in_process.max_sessions, options.sessions);
  target = open_bench_target(flags);
  if (!target->in_process() && options.server_pid <= 0) {
    throw CommandError(
        "--server-pid is required with --server: the soak samples that process's RSS");
  }
  SoakParams params;
  params.load.sessions = options.sessions;
  params.load.hz = options.hz;
  params.load.duration_s = options.duration_s;
  params.load.seed = options.flags.config.seed.value_or(1);
  params.load.config = to_client(resolve_config(options.flags.config));
  params.load.map_name = target->map_name();
  params.sample_period_s = options.sample_s;
  params.rss_warmup_s =
      options.rss_warmup_s >= 0.0 ? options.rss_warmup_s : std::min(60.0, options.duration_s / 4.0);
  params.rss_tolerance_percent = options.rss_tolerance_percent;
  params.server_pid = target->in_process() ? 0 : static_cast<pid_t>(options.server_pid);
  params.on_sample = [](const RssSample& s) {
    std::fprintf(stderr, "soak t=%.0f s rss=%.1f MiB sent=%llu answered=%llu\n", s.elapsed_s,
                 static_cast<double>(s.rss_kib) / 1024.0, static_cast<unsigned long long>(s.sent),
                 static_cast<unsigned long long>(s.answered));
  };
  std::printf(
      "bench soak: %zu sessions @ %.2f Hz for %.0f s, RSS of %s every %.0f s, flat "
      "within %.0f %% after %.0f s, %s\n",
      options.sessions, options.hz, options.duration_s,
      target->in_process() ? "this process (server and clients)"
                           : ("pid " + std::to_string(options.server_pid)).c_str(),
      options.sample_s, options.rss_tolerance_percent, params.rss_warmup_s,
      describe(*target).c_str());
  std::fflush(stdout);
  Result<SoakReport> report = run_soak(target->client(), params);
  if (!report.ok()) throw CommandError(report.error());
  if (!options.out_path.empty()) write_csv(*report, options.out_path);
  if (!options.plot_path.empty()) write_plot(*report, options, options.plot_path);
  std::printf("%s\n", summary_line(report->load).c_str());
  std::printf("%s\n", report->rss.message.c_str());
  size_t matching = 0;
  for (const RobotTally& r : report->load.robots) {
    if (r.lost == 0 && r.counters_match) ++matching;
  }
  std::printf("sessions with poses == sent - reported drops and matching counters: %zu of %zu\n",
              matching, report->load.robots.size());
  if (!report->passed()) {
    for (const std::string& f : report->failures) std::printf("FAIL: %s\n", f.c_str());
    throw CommandError("soak failed: " + report->failures.front());
  }
  std::printf("soak passed\n");
}

}  // namespace

void add_bench_soak_subcommand(CLI::App& bench) {
  auto options = std::make_shared<SoakOptions>();
  CLI::App* command = bench.add_subcommand(
      "soak", "Sessions stream for a long time; check RSS flat, no errors, nothing lost");
  add_net_bench_flags(*command, options->flags);
  command->add_option("--sessions", options->sessions, "Robots streaming at once")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--hz", options->hz, "Scans per second per robot")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--duration", options->duration_s, "Seconds of streaming")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--sample-s", options->sample_s, "Seconds between RSS samples")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--rss-warmup", options->rss_warmup_s,
                      "Seconds before RSS must be flat (default: min(60, duration / 4))");
  command
      ->add_option("--rss-tolerance", options->rss_tolerance_percent,
                   "RSS may move this many percent from its post-warm-up value")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--server-pid", options->server_pid,
                      "PID of the external server (with --server) whose RSS is sampled");
  command->add_option("--out", options->out_path, "Write the RSS samples as CSV");
  command->add_option("--plot", options->plot_path, "Write the RSS curve as an SVG plot");
  command->callback([options] { run(*options); });
}

}  // namespace psoloc
