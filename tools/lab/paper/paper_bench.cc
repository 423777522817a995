#include "tools/lab/paper/paper_bench.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <thread>

#include "core/config/config_presets.h"
#include "tools/lab/paper/bench_context.h"
#include "tools/lab/report/verdict.h"

namespace psoloc {

uint64_t BenchContext::trial_seed(uint64_t experiment, uint64_t row, uint64_t trial) const {
  // splitmix-style mixing of (master seed, experiment, row, trial).
  Rng rng(options.seed * 0x9E3779B97F4A7C15ULL + experiment * 1000003ULL + row * 7919ULL + trial);
  return rng.next_u64();
}

SimulationConfig BenchContext::path_simulation(double pcl_percent, double pcc_percent,
                                               int trial) const {
  SimulationConfig sim;
  sim.pcl_percent = pcl_percent;
  sim.pcc_percent = pcc_percent;
  // The row is the condition itself (in 0.001 % steps), never its place in a sweep.
  const uint64_t row = static_cast<uint64_t>(std::llround(1000.0 * pcl_percent)) * 1000003ULL +
                       static_cast<uint64_t>(std::llround(1000.0 * pcc_percent));
  sim.seed = trial_seed(1, row, static_cast<uint64_t>(trial));
  return sim;
}

ReportTable summary_table(const BenchContext& context) {
  ReportTable table{"summary", {"paper result", "paper"}, {}};
  for (const BenchPreset& p : context.presets) {
    table.headers.push_back("psoloc, " + p.name + " preset");
    table.headers.push_back("verdict (" + p.name + " preset)");
  }
  std::vector<SummaryRow> rows = context.summary;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SummaryRow& a, const SummaryRow& b) { return a.order < b.order; });
  for (const SummaryRow& r : rows) {
    std::vector<std::string> cells = {r.result, r.paper};
    for (size_t k = 0; k < context.presets.size(); ++k) {
      cells.push_back(k < r.values.size() ? r.values[k] : "n/a");
      cells.push_back(k < r.verdicts.size() ? r.verdicts[k] : "n/a");
    }
    table.rows.push_back(cells);
  }
  return table;
}

double BenchContext::paper(const std::string& key) const {
  const std::optional<ReferenceValue> v = reference.find(key);
  return v ? v->value : std::numeric_limits<double>::quiet_NaN();
}

std::string BenchContext::paper_cell(const std::string& key, int decimals) const {
  const std::optional<ReferenceValue> v = reference.find(key);
  return v ? fixed(v->value, decimals) : "n/a";
}

namespace {

std::string read_first_line_with(const char* path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  double one = 0.0;
  double five = 0.0;
  double fifteen = 0.0;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return fixed(one, 2) + " / " + fixed(five, 2) + " / " + fixed(fifteen, 2);
}

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

// The bench's columns: a preset (config_presets.h) with its label in the tables.
Result<BenchPreset> preset_by_name(const std::string& name) {
  if (name != "paper" && name != "default") {
    return make_error("--preset: unknown preset '" + name + "' (expected paper or default)");
  }
  // The paper's experiments are Algorithm 4 pairs and per-pose Algorithm 5 runs; the
  // default verifies only after several scans (GlobalLocalizer), so a pair experiment
  // measures the default's Algorithm 4 form: its swarm, fitness and ALM settings as
  // room_preset(). bench integrity measures the default itself.
  const std::string config_name = name == "default" ? "room" : name;
  Result<LocalizerConfig> config = preset_config(config_name);
  if (!config.ok()) return make_error("--preset: " + config.error());
  const std::string label = config_name + "_preset";
  const std::string title = name == "paper" ? "psoloc, paper's optimizer + fitness (" + label + ")"
                                            : "psoloc Algorithm 4 (" + label + ")";
  return BenchPreset{name, label, title, *config};
}

}  // namespace

Result<PaperBenchSummary> run_paper_bench(const PaperBenchOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_s();
  BenchContext context;
  context.options = options;
  context.seeds = options.seeds > 0 ? options.seeds : (options.quick ? 2 : 10);
  if (options.presets.empty()) return make_error("--preset: at least one preset is needed");
  for (const std::string& name : options.presets) {
    Result<BenchPreset> preset = preset_by_name(name);
    if (!preset.ok()) return make_error(preset.error());
    context.presets.push_back(std::move(preset).value());
  }
  Result<PaperReference> reference = PaperReference::load(options.reference_path);
  if (!reference.ok()) return make_error("--reference: " + reference.error());
  context.reference = std::move(reference).value();

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return make_error("--out: " + options.out_dir.string() + ": " + ec.message());

  const std::string load_before = load_average();
  ReportWriter report(options.out_dir);
  report.heading(1, "psoloc and the paper: the PSO-ALM experiments reproduced");
  if (options.quick) {
    const std::string banner = "INDICATIVE ONLY: a --quick run, " + std::to_string(context.seeds) +
                               " seeds per row and a subset of every sweep; the verdicts need "
                               "the full run (psoloc-lab bench paper --seeds 10).";
    report.paragraph("> **" + banner + "**");
    std::fprintf(options.progress != nullptr ? options.progress : stderr, "%s\n", banner.c_str());
  }
  std::string header =
      "Generated by `psoloc-lab bench paper" + std::string(options.quick ? " --quick" : "") +
      " --seeds " + std::to_string(context.seeds) + " --seed " + std::to_string(options.seed) +
      "` on " + now_utc() + ". Every psoloc number below is measured by that run; the paper's " +
      "numbers are read from `" + context.reference.path().filename().string() + "` (" +
      context.reference.source() + ").";
  report.paragraph(header);
  const LocalizerConfig defaults = room_preset();
  std::string columns =
      "Two psoloc configurations are compared with the paper. `paper_preset()` is Table 1's "
      "gbest PSO, the paper's magnitude ALM check and plain Eq. (3) on equidistant wall points. "
      "`room_preset()` is psoloc's Algorithm 4 (the default's swarm and fitness; the default "
      "itself verifies a pose only after several scans of multi-hypothesis evidence, which a "
      "pair experiment cannot give, and is measured by `psoloc-lab bench integrity`): a "
      "constricted ring PSO, the SE(2) ALM check, " +
      std::to_string(defaults.alm.hypotheses) +
      " hypotheses pooled over the repeats with a twin gate (a consistent ALM pair above " +
      fixed(defaults.alm.pair_fitness_gate_m, 2) + " m mean fitness is searched again, at most " +
      std::to_string(defaults.alm.gate_repeats) + " more times), at most " +
      std::to_string(defaults.alm.max_repeats) +
      " repeats, local refinement and a truncated (robust) fitness on a distance field. The "
      "world is psoloc's reconstruction of the 4 x 3.2 m lab (core/sim/bundled_workspace.h), "
      "simulated with Eq. (4) and Eq. (5); the paper's Tables 2-5 are real-lab numbers, so "
      "those comparisons are indicative, not like for like. A psoloc number *reproduces* the "
      "paper's when it is within " +
      fixed(100.0 * kReproducedRelative, 0) +
      " % of it (or the stated floor); otherwise the verdict says *differs because ...* when "
      "the run's own data name a cause, else *not reproduced*.";
  report.heading(2, "Summary");
  report.placeholder("summary");
  report.paragraph(columns);

  run_headline_accuracy(context, report);
  run_simulation_grid(context, report);
  run_population_sweep(context, report);
  run_fov_sweep(context, report);
  run_odometry_comparison(context, report);
  run_optimizer_comparison(context, report);
  run_obstacles(context, report);
  run_convergence(context, report);
  report.fill("summary", report.table_markdown(summary_table(context)));

  report.heading(2, "Machine");
  report.paragraph(
      std::to_string(std::thread::hardware_concurrency()) + " cores (nproc), " +
      read_first_line_with("/proc/cpuinfo", "model name") +
      ", load average (1/5/15 min) at start " + load_before +
      ". The machine is shared, so wall times are noisy: times are CPU time of the localizing "
      "thread (clock_gettime(CLOCK_THREAD_CPUTIME_ID)), single-threaded C++ (Release), against "
      "the paper's MATLAB / Python on an i7-14700.");

  PaperBenchSummary summary;
  summary.seeds = context.seeds;
  summary.quick = options.quick;
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.cpu_s = process_cpu_s() - cpu_start;
  report.heading(2, "Run");
  report.paragraph("Total: " + fixed(summary.wall_s, 1) + " s wall, " + fixed(summary.cpu_s, 1) +
                   " s CPU; load average at the end " + load_average() + ".");
  if (Status s = report.finish(); !s.ok()) return make_error("--out: " + s.error());
  summary.report_path = options.out_dir / "report.md";
  for (const auto& entry : std::filesystem::directory_iterator(options.out_dir, ec)) {
    summary.files.push_back(entry.path());
  }
  return summary;
}

}  // namespace psoloc
