#include "tools/lab/integrity/integrity_bench.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "core/common/random.h"
#include "core/common/sample_stats.h"
#include "core/eval/reference_check.h"
#include "core/geometry/angle.h"
#include "core/io/carmen_log.h"
#include "core/io/carmen_writer.h"
#include "core/localize/make_localizer.h"
#include "core/sim/lidar_layout.h"
#include "core/sim/random_path.h"
#include "core/sim/simulation.h"
#include "core/sim/worlds/worlds.h"
#include "tools/lab/integrity/hypotheses_figure.h"
#include "tools/lab/integrity/integrity_score.h"
#include "tools/lab/real/real_dataset.h"
#include "tools/lab/report/machine_load.h"
#include "tools/lab/report/report_writer.h"
#include "tools/psoloc/run/config_options.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {
namespace {

// The sensors of issue 10: Pepper's three narrow lasers, and one wide laser.
const std::vector<std::string> kSensors = {"pepper", "single270"};
// Range noise, Eq. (5), percent.
const std::vector<double> kNoisePercent = {1.0, 5.0};

// One run: a world x sensor x noise x seed, or a log x start.
struct RunSpec {
  std::string source;  // world or log name
  std::string sensor;  // layout name, or "log"
  double noise_percent = 0.0;
  uint64_t seed = 0;
  size_t start = 0;  // real logs: first scan
};

struct RunOutcome {
  RunScore score;
  double cpu_ms = 0.0;            // process() CPU time over the run
  std::vector<JudgedScan> scans;  // kept for the figure's run only
  std::string error;
  // Simulation: the path step from which no look-alike explains the scans.
  std::optional<size_t> unique_from;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The configuration `psoloc localize --preset PRESET` uses (no flags: "default"),
// with this run's seed.
LocalizerConfig preset_config(const std::string& preset, uint64_t seed) {
  ConfigOptions options;
  options.preset = preset;
  options.seed = seed;
  return resolve_config(options);
}

// Feeds scans [begin, end) of `log`; odometry_delta[i] moves scan i-1 to scan i.
Result<RunOutcome> feed(const Map& map, const LocalizerConfig& config, const CarmenLog& log,
                        const std::vector<Pose2>& deltas, size_t begin, size_t end,
                        const std::function<std::optional<Pose2>(size_t)>& truth_of,
                        std::optional<size_t> unique_from, const PoseTolerance& tolerance,
                        bool keep_scans) {
  Result<std::unique_ptr<Localizer>> localizer = make_localizer(map, config);
  if (!localizer.ok()) return make_error(localizer.error());
  RunOutcome out;
  std::vector<JudgedScan> scans;
  scans.reserve(end - begin);
  for (size_t i = begin; i < end; ++i) {
    const double start = thread_cpu_ms();
    JudgedScan s;
    s.result = (*localizer)->process(log.scans[i].scan, i == begin ? Pose2() : deltas[i]);
    out.cpu_ms += thread_cpu_ms() - start;
    s.result.swarm.clear();
    s.result.convergence.clear();
    const std::optional<Pose2> truth = truth_of(i);
    s.judged = truth.has_value();
    if (truth) s.truth = *truth;
    scans.push_back(std::move(s));
  }
  out.score = score_run(scans, unique_from, tolerance);
  if (keep_scans) out.scans = std::move(scans);
  return out;
}

// Runs `tasks` on `jobs` threads; each writes only its own slot.
void run_parallel(std::vector<std::function<void()>>& tasks, int jobs) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < tasks.size(); i = next++) tasks[i]();
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
}

std::string percent(size_t part, size_t whole) {
  return whole == 0 ? "n/a"
                    : fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 1);
}

std::string median_scans_to_fix(const std::vector<size_t>& values, size_t runs) {
  if (values.empty()) return "none of " + std::to_string(runs);
  return fixed(median(std::vector<double>(values.begin(), values.end())), 1) + " (" +
         std::to_string(values.size()) + "/" + std::to_string(runs) + " fixed)";
}

// The command lines that repeat simulated run `spec` (the bench localizes the log
// `psoloc simulate` writes, through its text, with the run's seed).
std::string reproduce_command(const RunSpec& spec, const IntegrityBenchOptions& options) {
  const std::string seed = std::to_string(spec.seed);
  return "psoloc simulate --world " + spec.source + " --lasers " + spec.sensor + " --pcl " +
         fixed(spec.noise_percent, 0) + " --seed " + seed +
         (options.random_paths ? " --random-path " + seed : "") +
         (options.odometry_error ? " --odom-slip --odom-drift" : "") +
         " --out run.log --map-out map.yaml && psoloc localize --map map.yaml --log run.log "
         "--seed " +
         seed + (options.preset == "default" ? "" : " --preset " + options.preset);
}

// One row of the table: several runs of one configuration.
struct Row {
  std::string source;
  std::string sensor;
  std::string noise;
  size_t runs = 0;
  RunScore total;
  std::vector<size_t> scans_to_fix;
  double cpu_ms = 0.0;
  std::string unique;  // where the first unique observation is
};

std::vector<std::string> row_cells(const Row& r) {
  const RunScore& t = r.total;
  return {r.source,
          r.sensor,
          r.noise,
          std::to_string(r.runs),
          std::to_string(t.scans),
          std::to_string(t.verified),
          std::to_string(t.wrong),
          percent(t.verified, t.scans),
          r.unique.empty() ? percent(t.verified_after_unique, t.after_unique) : r.unique,
          median_scans_to_fix(r.scans_to_fix, r.runs),
          percent(t.ambiguous, t.scans),
          t.nees_count == 0 ? "n/a" : fixed(t.nees_sum / static_cast<double>(t.nees_count), 2),
          t.nees_count_all == 0 ? "n/a"
                                : fixed(t.nees_sum_all / static_cast<double>(t.nees_count_all), 1),
          t.unverified_nees_count == 0
              ? "n/a"
              : fixed(t.unverified_nees_sum / static_cast<double>(t.unverified_nees_count), 2),
          t.scans == 0 ? "n/a" : fixed(t.hypotheses_sum / static_cast<double>(t.scans), 2),
          t.scans == 0 ? "n/a" : fixed(r.cpu_ms / static_cast<double>(t.scans), 2)};
}

const std::vector<std::string> kRowHeaders = {"world / log",
                                              "sensor",
                                              "range noise",
                                              "runs",
                                              "scans",
                                              "verified",
                                              "wrong verified",
                                              "coverage [%]",
                                              "coverage after first unique observation [%]",
                                              "median scans to first fix",
                                              "AMBIGUOUS [%]",
                                              "mean NEES (correct verified)",
                                              "mean NEES (all verified)",
                                              "mean NEES (unverified, estimate at the truth)",
                                              "mean hypotheses",
                                              "CPU per scan [ms]"};

const std::vector<std::string> kWindowHeaders = {"log",
                                                 "windows",
                                                 "localized and stayed right",
                                                 "verified",
                                                 "wrong verified",
                                                 "median scans to first fix",
                                                 "coverage after first fix [%]",
                                                 "mean error (correct verified) [cm]",
                                                 "CPU per scan [ms]"};

const std::vector<std::string> kReferenceCheckHeaders = {"log",
                                                         "scans",
                                                         "reference file scans",
                                                         "file scans contradicted by their scan",
                                                         "scans contradicted by their scan",
                                                         "judged scans"};

const std::vector<std::string> kWholeLogHeaders = {"log",
                                                   "scans",
                                                   "judged",
                                                   "verified",
                                                   "wrong verified",
                                                   "scans to first fix",
                                                   "coverage [%]",
                                                   "coverage after first fix [%]",
                                                   "mean error (correct verified) [cm]",
                                                   "CPU per scan [ms]"};

// A global-start window succeeds when it localizes and no verified pose is wrong.
bool stayed_right(const RunScore& score) { return score.scans_to_fix && score.wrong == 0; }

}  // namespace

Result<IntegrityBenchSummary> run_integrity_bench(const IntegrityBenchOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const int seeds = options.seeds > 0 ? options.seeds : (options.quick ? 2 : 20);
  const int starts = options.real_starts > 0 ? options.real_starts : (options.quick ? 2 : 20);
  const size_t real_scans =
      options.real_scans > 0 ? options.real_scans : (options.quick ? 100 : 150);
  const int windows =
      options.windows < 0 ? 0 : (options.windows > 0 ? options.windows : (options.quick ? 1 : 10));
  const size_t window_scans =
      options.window_scans > 0 ? options.window_scans : (options.quick ? 200 : 1000);
  std::vector<World> worlds;
  for (World& w : all_worlds()) {
    if (!options.simulation) break;
    if (options.worlds.empty() ||
        std::find(options.worlds.begin(), options.worlds.end(), w.name) != options.worlds.end()) {
      worlds.push_back(std::move(w));
    }
  }
  for (const std::string& name : options.worlds) {
    if (Result<World> w = world_by_name(name); !w.ok()) return make_error("--world: " + w.error());
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return make_error(options.out_dir.string() + ": cannot create: " + ec.message());
  // Fail on a bad default before any work.
  try {
    (void)preset_config(options.preset, options.seed);
  } catch (const std::exception& e) {
    return make_error("--preset " + options.preset + ": " + e.what());
  }

  // Simulation: one task per world x sensor x noise x seed.
  struct SimGroup {
    const World* world;
    std::string sensor;
    double noise;
    std::optional<size_t> unique_from;
    SimulationConfig sim;
  };
  std::vector<SimGroup> groups;
  for (const World& world : worlds) {
    for (const std::string& sensor : kSensors) {
      Result<LidarLayout> layout = lidar_layout_by_name(sensor);
      if (!layout.ok()) return make_error(layout.error());
      for (double noise : kNoisePercent) {
        SimGroup g{&world, sensor, noise, first_unique_step(world, *layout), {}};
        g.sim.workspace = world.map;
        g.sim.layout = *layout;
        g.sim.path = world_path_steps(world);
        g.sim.pcl_percent = noise;
        g.sim.odometry.slip = options.odometry_error;
        g.sim.odometry.drift = options.odometry_error;
        groups.push_back(std::move(g));
      }
    }
  }
  std::vector<RunSpec> specs;
  std::vector<size_t> spec_group;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    for (int s = 0; s < seeds; ++s) {
      specs.push_back({groups[gi].world->name, groups[gi].sensor, groups[gi].noise,
                       options.seed * 1000003ULL + static_cast<uint64_t>(s), 0});
      spec_group.push_back(gi);
    }
  }

  // Real logs: loaded first (each builds its map from the corrected log).
  std::vector<std::string> log_names =
      options.logs.empty() ? std::vector<std::string>{"intel", "aces", "fr079", "mit-csail"}
                           : options.logs;
  std::vector<RealDataset> datasets;
  std::string real_note;
  if (options.real) {
    for (const std::string& name : log_names) {
      const RealDatasetSpec spec = real_dataset_spec(options.data_dir, name);
      // Every file the dataset needs (load_real_dataset() fails on a missing one).
      std::string absent;
      for (const auto& path : {spec.corrected, spec.raw, spec.reference, spec.relations}) {
        if (!std::filesystem::exists(path)) absent += (absent.empty() ? "" : ", ") + path.string();
      }
      if (!absent.empty()) {
        real_note.append("Real log ").append(name).append(" skipped: ").append(absent);
        real_note += " absent. ";
        continue;
      }
      Result<RealDataset> data = load_real_dataset(spec, RealLoadOptions{});
      if (!data.ok()) return make_error(data.error());
      datasets.push_back(std::move(data).value());
    }
  }
  std::vector<std::vector<size_t>> real_starts(datasets.size());
  for (size_t d = 0; d < datasets.size(); ++d) {
    const size_t n = datasets[d].log.scans.size();
    if (n <= real_scans) continue;
    // Evenly spaced over the log, each leaving real_scans scans to run.
    for (int k = 0; k < starts; ++k) {
      real_starts[d].push_back(static_cast<size_t>(k) * (n - real_scans) /
                               static_cast<size_t>(std::max(1, starts)));
    }
  }
  std::vector<std::vector<size_t>> window_starts(datasets.size());
  for (size_t d = 0; d < datasets.size(); ++d) {
    const size_t n = datasets[d].log.scans.size();
    if (n < window_scans) continue;
    for (int k = 0; k < windows; ++k) {
      window_starts[d].push_back(windows == 1 ? 0
                                              : static_cast<size_t>(k) * (n - window_scans) /
                                                    static_cast<size_t>(windows - 1));
    }
  }
  const bool whole_logs = options.whole_logs && !options.quick;
  size_t real_runs = whole_logs ? datasets.size() : 0;
  for (const auto& s : real_starts) real_runs += s.size();
  for (const auto& s : window_starts) real_runs += s.size();

  std::vector<RunOutcome> sim_out(specs.size());
  std::vector<std::vector<RunOutcome>> real_out(datasets.size());
  std::vector<std::vector<RunOutcome>> window_out(datasets.size());
  std::vector<std::vector<RunOutcome>> whole_out(datasets.size());
  for (size_t d = 0; d < datasets.size(); ++d) {
    real_out[d].resize(real_starts[d].size());
    window_out[d].resize(window_starts[d].size());
    whole_out[d].resize(whole_logs ? 1 : 0);
  }

  Progress progress("integrity", specs.size() + real_runs, options.progress,
                    options.progress != nullptr && isatty(fileno(options.progress)) == 1);
  std::mutex progress_mutex;
  const auto tick = [&] {
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress.tick();
  };

  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < specs.size(); ++i) {
    tasks.push_back([&, i] {
      const SimGroup& g = groups[spec_group[i]];
      SimulationConfig sim = g.sim;
      sim.seed = specs[i].seed;
      std::optional<size_t> unique_from = g.unique_from;
      if (options.random_paths) {
        // The random path of the run's own seed (`psoloc simulate --random-path S`).
        Result<World> world = with_random_path(*g.world, specs[i].seed);
        if (!world.ok()) {
          sim_out[i].error = world.error();
          tick();
          return;
        }
        sim.path = world_path_steps(*world);
        unique_from = first_unique_step(*world, sim.layout);
      }
      Result<SimulationResult> made = run_simulation(sim);
      // The log `psoloc simulate` writes and `psoloc localize` reads: through its
      // text, so that a run of this bench is the same run from the command line.
      Result<CarmenLog> read =
          made.ok() ? carmen_round_trip(made->log) : Result<CarmenLog>(make_error(made.error()));
      if (!read.ok()) {
        sim_out[i].error = read.error();
        tick();
        return;
      }
      const CarmenLog& log = *read;
      const std::vector<Pose2> deltas = odometry_deltas(log);
      // The figure shows the first seed of each world with Pepper at 1 %.
      const bool keep = specs[i].seed == specs.front().seed && g.sensor == kSensors.front() &&
                        g.noise == kNoisePercent.front();
      Result<RunOutcome> run = feed(
          Map(g.world->map), preset_config(options.preset, specs[i].seed), log, deltas, 0,
          log.scans.size(), [&log](size_t k) { return log.scans[k].true_pose; }, unique_from,
          kSimulationTolerance, keep);
      if (run.ok()) {
        sim_out[i] = std::move(run).value();
      } else {
        sim_out[i].error = run.error();
      }
      sim_out[i].unique_from = unique_from;
      tick();
    });
  }
  // One global start on a real log: scans [begin, begin + count) to a fresh localizer.
  const auto real_task = [&](size_t d, size_t k, size_t begin, size_t count, RunOutcome* out) {
    return [&, d, k, begin, count, out] {
      const RealDataset& data = datasets[d];
      Result<RunOutcome> run = feed(
          Map(data.map), preset_config(options.preset, options.seed + k), data.log,
          data.odometry_deltas, begin, begin + count,
          [&](size_t i) -> std::optional<Pose2> {
            if (!reference_trusted(data, i, kReferenceTolerance)) return std::nullopt;
            return data.reference[i];
          },
          std::nullopt, kReferenceTolerance, false);
      if (run.ok()) {
        *out = std::move(run).value();
      } else {
        out->error = run.error();
      }
      tick();
    };
  };
  for (size_t d = 0; d < datasets.size(); ++d) {
    if (whole_logs) {
      tasks.push_back(real_task(d, 0, 0, datasets[d].log.scans.size(), &whole_out[d].front()));
    }
  }
  for (size_t d = 0; d < datasets.size(); ++d) {
    // The long windows first: with --jobs > 1 the short starts fill in behind them.
    for (size_t k = 0; k < window_starts[d].size(); ++k) {
      tasks.push_back(real_task(d, k, window_starts[d][k], window_scans, &window_out[d][k]));
    }
  }
  for (size_t d = 0; d < datasets.size(); ++d) {
    for (size_t k = 0; k < real_starts[d].size(); ++k) {
      tasks.push_back(real_task(d, k, real_starts[d][k], real_scans, &real_out[d][k]));
    }
  }
  run_parallel(tasks, options.jobs);
  progress.finish();
  for (const RunOutcome& o : sim_out) {
    if (!o.error.empty()) return make_error(o.error);
  }
  for (const auto* outs_of_log : {&real_out, &window_out, &whole_out}) {
    for (const auto& outs : *outs_of_log) {
      for (const RunOutcome& o : outs) {
        if (!o.error.empty()) return make_error(o.error);
      }
    }
  }

  // Rows.
  IntegrityBenchSummary summary;
  std::vector<Row> rows;
  ReportTable runs_table{
      "integrity_runs",
      {"world / log", "sensor", "range noise", "seed / start scan", "scans", "verified",
       "wrong verified", "AMBIGUOUS", "scans to first fix", "NEES sum (correct verified)",
       "NEES count", "NEES sum (unverified, estimate at the truth)", "its count",
       "first unique scan"},
      {}};
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const SimGroup& g = groups[gi];
    Row row{g.world->name,       g.sensor, "+-" + fixed(g.noise, 0) + " %", 0, {}, {}, 0.0,
            "n/a (never unique)"};
    for (size_t i = 0; i < specs.size(); ++i) {
      if (spec_group[i] != gi) continue;
      const RunOutcome& o = sim_out[i];
      if (o.unique_from) row.unique.clear();
      ++row.runs;
      accumulate(row.total, o.score);
      if (o.score.scans_to_fix) row.scans_to_fix.push_back(*o.score.scans_to_fix);
      row.cpu_ms += o.cpu_ms;
      runs_table.rows.push_back(
          {row.source, row.sensor, row.noise, std::to_string(specs[i].seed),
           std::to_string(o.score.scans), std::to_string(o.score.verified),
           std::to_string(o.score.wrong), std::to_string(o.score.ambiguous),
           o.score.scans_to_fix ? std::to_string(*o.score.scans_to_fix) : "none",
           fixed(o.score.nees_sum, 3), std::to_string(o.score.nees_count),
           fixed(o.score.unverified_nees_sum, 3), std::to_string(o.score.unverified_nees_count),
           o.unique_from ? std::to_string(*o.unique_from) : "never"});
    }
    summary.sim_verified += row.total.verified;
    summary.sim_wrong += row.total.wrong;
    rows.push_back(std::move(row));
  }
  Row sim_total{"all worlds", "both", "both", 0, {}, {}, 0.0, ""};
  for (const Row& r : rows) {
    sim_total.runs += r.runs;
    accumulate(sim_total.total, r.total);
    sim_total.scans_to_fix.insert(sim_total.scans_to_fix.end(), r.scans_to_fix.begin(),
                                  r.scans_to_fix.end());
    sim_total.cpu_ms += r.cpu_ms;
  }
  if (!rows.empty()) rows.push_back(sim_total);
  for (size_t d = 0; d < datasets.size(); ++d) {
    Row row{datasets[d].name, "log", "real", 0, {}, {}, 0.0, "n/a (real log)"};
    for (size_t k = 0; k < real_out[d].size(); ++k) {
      const RunOutcome& o = real_out[d][k];
      ++row.runs;
      accumulate(row.total, o.score);
      if (o.score.scans_to_fix) row.scans_to_fix.push_back(*o.score.scans_to_fix);
      row.cpu_ms += o.cpu_ms;
      runs_table.rows.push_back(
          {row.source, row.sensor, row.noise, std::to_string(real_starts[d][k]),
           std::to_string(o.score.scans), std::to_string(o.score.verified),
           std::to_string(o.score.wrong), std::to_string(o.score.ambiguous),
           o.score.scans_to_fix ? std::to_string(*o.score.scans_to_fix) : "none",
           fixed(o.score.nees_sum, 3), std::to_string(o.score.nees_count),
           fixed(o.score.unverified_nees_sum, 3), std::to_string(o.score.unverified_nees_count),
           "n/a"});
    }
    summary.real_verified += row.total.verified;
    summary.real_wrong += row.total.wrong;
    rows.push_back(std::move(row));
  }
  // The global-start windows: one row per log, and every window.
  ReportTable windows_table{"integrity_windows", kWindowHeaders, {}};
  ReportTable window_runs{
      "integrity_window_runs",
      {"log", "start scan", "scans", "judged", "verified", "wrong verified", "scans to first fix",
       "coverage after first fix [%]", "localized and stayed right"},
      {}};
  for (size_t d = 0; d < datasets.size(); ++d) {
    if (window_out[d].empty()) continue;
    RunScore total;
    std::vector<size_t> to_fix;
    size_t right = 0;
    double cpu_ms = 0.0;
    for (size_t k = 0; k < window_out[d].size(); ++k) {
      const RunOutcome& o = window_out[d][k];
      accumulate(total, o.score);
      cpu_ms += o.cpu_ms;
      if (o.score.scans_to_fix) to_fix.push_back(*o.score.scans_to_fix);
      const bool ok = stayed_right(o.score);
      if (ok) ++right;
      window_runs.rows.push_back(
          {datasets[d].name, std::to_string(window_starts[d][k]), std::to_string(o.score.scans),
           std::to_string(o.score.judged), std::to_string(o.score.verified),
           std::to_string(o.score.wrong),
           o.score.scans_to_fix ? std::to_string(*o.score.scans_to_fix) : "none",
           percent(o.score.verified_after_fix, o.score.after_fix), ok ? "yes" : "no"});
    }
    summary.windows += window_out[d].size();
    summary.windows_right += right;
    summary.window_wrong += total.wrong;
    windows_table.rows.push_back(
        {datasets[d].name, std::to_string(window_out[d].size()),
         std::to_string(right) + " of " + std::to_string(window_out[d].size()),
         std::to_string(total.verified), std::to_string(total.wrong),
         median_scans_to_fix(to_fix, window_out[d].size()),
         percent(total.verified_after_fix, total.after_fix),
         total.verified > total.wrong
             ? fixed(100.0 * total.error_sum_m / static_cast<double>(total.verified - total.wrong),
                     1)
             : "n/a",
         total.scans == 0 ? "n/a" : fixed(cpu_ms / static_cast<double>(total.scans), 2)});
  }
  // Each whole log from its first scan.
  ReportTable whole_table{"integrity_whole_logs", kWholeLogHeaders, {}};
  for (size_t d = 0; d < datasets.size(); ++d) {
    if (whole_out[d].empty()) continue;
    const RunOutcome& o = whole_out[d].front();
    const RunScore& t = o.score;
    whole_table.rows.push_back(
        {datasets[d].name, std::to_string(t.scans), std::to_string(t.judged),
         std::to_string(t.verified), std::to_string(t.wrong),
         t.scans_to_fix ? std::to_string(*t.scans_to_fix) : "none", percent(t.verified, t.judged),
         percent(t.verified_after_fix, t.after_fix),
         t.verified > t.wrong
             ? fixed(100.0 * t.error_sum_m / static_cast<double>(t.verified - t.wrong), 1)
             : "n/a",
         t.scans == 0 ? "n/a" : fixed(o.cpu_ms / static_cast<double>(t.scans), 2)});
    summary.real_verified += t.verified;
    summary.real_wrong += t.wrong;
  }
  // The judge's own check: where the reference's own scan contradicts it.
  ReportTable reference_table{"integrity_reference_check", kReferenceCheckHeaders, {}};
  for (const RealDataset& data : datasets) {
    size_t file_scans = 0, contradicted = 0, file_contradicted = 0, judged = 0;
    for (size_t i = 0; i < data.log.scans.size(); ++i) {
      const bool c = data.reference_fit.contradicted[i];
      file_scans += data.referenced[i];
      contradicted += c;
      file_contradicted += c && data.referenced[i];
      judged += reference_trusted(data, i, kReferenceTolerance);
    }
    reference_table.rows.push_back({data.name, std::to_string(data.log.scans.size()),
                                    std::to_string(file_scans), std::to_string(file_contradicted),
                                    std::to_string(contradicted), std::to_string(judged)});
  }
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // The report: what was run and how long it took, then the table.
  ReportWriter report(options.out_dir);
  report.heading(1, "Integrity: is a verified pose ever wrong? (" +
                        (options.preset == "default" ? std::string("default configuration")
                                                     : "--preset " + options.preset) +
                        (options.random_paths && !worlds.empty() ? ", random paths" : "") + ")");
  if (options.quick) {
    report.paragraph(
        "**--quick: indicative only.** A few seeds, starts and scans; the numbers below are "
        "not the benchmark's.");
  }
  if (options.odometry_error) {
    report.paragraph(
        "**--odom-error: the simulated odometry slips and drifts** (core/sim/odometry_noise.h, "
        "`psoloc simulate --odom-slip --odom-drift`); the real logs keep their own odometry.");
  }
  report.paragraph("Command: `" + options.command_line + "`  \nWall time: " +
                   fixed(summary.wall_s, 1) + " s on " + std::to_string(std::max(1, options.jobs)) +
                   " thread(s)  \nMachine: " + machine_load_line("") + " (at the end of the run)");
  ReportTable table{"integrity", kRowHeaders, {}};
  for (const Row& r : rows) table.rows.push_back(row_cells(r));
  report.table(table);
  const std::string path_note =
      options.random_paths
          ? "the random path of its own run seed S, not the world's hand-drawn one "
            "(`psoloc simulate --world NAME --lasers SENSOR --pcl NOISE --seed S --random-path S`, "
            "core/sim/random_path.h: a start uniform in the free space, then straight legs and "
            "turns on the spot, about the hand path's length, " +
                fixed(kMinClearanceM, 1) + " m from every wall"
          : "the world's whole hand-drawn path (`psoloc simulate --world NAME --lasers SENSOR "
            "--pcl NOISE --seed S`";
  const std::string unique_note =
      options.random_paths
          ? " The world's look-alikes are spelled for its hand path's start; on a random path "
            "one that does not apply there is ruled out at once, and one that applies but is not "
            "listed is missed, so this coverage is an upper estimate there; wrong verified poses "
            "are judged against the truth and stay exact."
          : "";
  report.paragraph(
      "Simulation: " + std::to_string(seeds) + " seeds per row; each run drives " + path_note +
      (options.odometry_error ? " (with --odom-slip --odom-drift)" : "") +
      ": the map is the world, no corner perturbation, " +
      (options.odometry_error ? "odometry with slip and drift" : "no odometry noise") +
      ") through a fresh localizer with the configuration `psoloc localize --preset " +
      options.preset +
      "` uses (`default`: no flags; seeded per run). A verified pose is a "
      "LOCALIZED one; it is wrong beyond 15 cm or 15 deg. Coverage after the first unique "
      "observation counts the scans from the first scan after which no look-alike of the world "
      "(core/sim/world.h) explains the scans; the symmetric rectangle has none." +
      unique_note);
  report.paragraph(
      "Real logs: " + std::to_string(starts) +
      " global starts per log, evenly spaced along the "
      "raw log, " +
      std::to_string(real_scans) +
      " scans fed from each start to a fresh localizer "
      "(no initial pose). Poses are judged against the reference (tools/lab/real: GMapping "
      "reference, odometry blend between its scans) only where it is trusted; wrong beyond "
      "0.5 m or 10 deg. " +
      real_note);
  if (!windows_table.rows.empty()) {
    report.heading(2, "Global starts on the real logs: " + std::to_string(windows) +
                          " windows of " + std::to_string(window_scans) + " scans per log");
    report.table(windows_table);
    report.paragraph(
        "Each window is the raw log cut at an evenly spaced start (the first at scan 0, the "
        "last ending at the log's end), fed to a fresh localizer with no initial pose. A window "
        "localized and stayed right when it got a LOCALIZED pose and none of its verified poses "
        "was wrong (beyond 0.5 m or 10 deg of the trusted reference). Coverage after the first "
        "fix: verified scans among the judged scans from the first fix on. Mean error: "
        "translation error of the correct verified poses against the reference (the "
        "reference's own error included). The map of each log is `psoloc map build` from its "
        "GMapping-corrected log (fr079: freiburg-079-corrected, mit-csail: csail-corrected), as "
        "tools/lab/real does.");
  }
  if (!whole_table.rows.empty()) {
    report.heading(2, "Whole logs from scan 0");
    report.table(whole_table);
    report.paragraph(
        "Each raw log from its first scan to its last through one fresh localizer (what "
        "`psoloc localize` with no flags does on the raw log). Coverage: verified scans among "
        "the judged ones (trusted reference); after the first fix: from the first LOCALIZED "
        "scan on.");
  }
  if (!reference_table.rows.empty()) {
    report.heading(2, "The judge's check of the reference");
    report.table(reference_table);
    report.paragraph(
        "A real-log pose is judged only where the reference can judge it: the odometry blend "
        "between two reference scans is tight (spread at most half the tolerance), and the "
        "reference's own scan does not contradict it. Contradicted: turned about its own "
        "position by more than the rotation tolerance (10 deg, up to " +
        fixed(kHeadingSweepTolerances, 0) +
        " tolerances, in 0.5 deg steps), the scan fits the log's map better than at the "
        "reference (the localizer's fitness, Eq. 3, with the default configuration's beams and "
        "truncation; tools/lab/real/reference_fit.h). The check reads the reference and the "
        "data only, never an estimate; a LOCALIZED pose on a scan it leaves out is counted "
        "neither right nor wrong.");
  }
  report.paragraph(
      "NEES: e^T P^-1 e of each verified pose's covariance P against the truth (3 is right for "
      "x, y, theta; the issue's target is a mean in [2, 4.5]). The first NEES column averages "
      "the correct verified poses, the second every verified pose (a wrong one weighs its "
      "metres in), the third the scans that are not verified: of their hypotheses (or their "
      "pose when they list none) the one at the truth, within the tolerance a verified pose is "
      "scored by, when there is one. On the real logs the reference's own error is in e. Scans "
      "to first fix: "
      "scans fed up to and including the first LOCALIZED one, median over the runs that got "
      "one. CPU: the localizer's process() thread CPU time per scan.");
  for (size_t i = 0; i < specs.size(); ++i) {
    if (sim_out[i].scans.empty()) continue;
    const std::string title = specs[i].source + ", " + specs[i].sensor + ", +-" +
                              fixed(specs[i].noise_percent, 0) + " %, seed " +
                              std::to_string(specs[i].seed);
    report.figure("hypotheses_" + specs[i].source + ".svg",
                  "Hypotheses over time: " + title +
                      " (each of the best four hypotheses' distance to the truth and the "
                      "LOCALIZED pose's; the status of every scan; the number of hypotheses and "
                      "the best one's share of the evidence)",
                  hypotheses_figure_svg(title, sim_out[i].scans));
  }
  ReportTable wrong_runs{
      "integrity_wrong_runs",
      {"world", "sensor", "range noise", "run seed", "wrong verified", "reproduce"},
      {}};
  for (size_t i = 0; i < specs.size(); ++i) {
    if (sim_out[i].score.wrong == 0) continue;
    wrong_runs.rows.push_back(
        {specs[i].source, specs[i].sensor, "+-" + fixed(specs[i].noise_percent, 0) + " %",
         std::to_string(specs[i].seed), std::to_string(sim_out[i].score.wrong),
         "`" + reproduce_command(specs[i], options) + "`"});
  }
  if (!wrong_runs.rows.empty()) {
    report.heading(2, "Simulated runs with a wrong verified pose");
    report.table(wrong_runs);
  }
  report.heading(2, "Every run");
  report.table(runs_table);
  if (!window_runs.rows.empty()) {
    report.heading(2, "Every global-start window");
    report.table(window_runs);
  }
  if (Status s = report.finish(); !s.ok()) return make_error(s.error());
  summary.report_path = options.out_dir / "report.md";
  return summary;
}

}  // namespace psoloc
