#include "tools/lab/real/real_bench.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <thread>

#include "core/common/sample_stats.h"
#include "core/geometry/angle.h"
#include "tools/lab/real/real_dataset.h"
#include "tools/lab/real/real_experiments.h"
#include "tools/lab/real/real_figures.h"
#include "tools/lab/report/machine_load.h"
#include "tools/lab/report/report_writer.h"
#include "tools/psoloc/run/progress.h"

namespace psoloc {
namespace {

// Figures and CSVs go into this folder beside real.md.
constexpr const char* kAssetDir = "real";

struct Variant {
  std::string name;
  std::string yaml;  // on top of default_preset()
};

// The ablation: each row removes part of the scaled search.
std::vector<Variant> ablation_variants() {
  return {
      {"Table 1 swarm: 70 particles x 100 iterations from uniform free-space poses",
       "global:\n  seed_samples: 70\n  seeds: 70\n  copies_per_seed: 1\n  iterations: 100\n"},
      {"free-space seeding, 1 PSO iteration (no swarm search)", "global:\n  iterations: 1\n"},
      {"seeding + ring PSO, a single tracked hypothesis",
       "global:\n  max_hypotheses: 1\n  new_hypotheses_per_search: 1\n"},
      {"default_preset() (all of it)", ""},
  };
}

// The tracking ablation: what the robust fitness, the beam subsampling and the
// motion prior of default_preset() each buy on the real logs (people, furniture).
std::vector<Variant> tracking_variants() {
  return {
      {"plain Eq. (3) (no truncation)", "fitness:\n  truncate_m: 0\n"},
      {"all 180 beams (no subsampling)", "beams:\n  max_beams_per_laser: 0\n"},
      {"no motion prior", "tracking:\n  prior_weight_m: 0\n"},
  };
}

struct TrackingVariantRun {
  std::string variant;
  TrackingRun run;
};

struct AblationRow {
  std::string variant;
  GlobalRun run;
};

struct LogResults {
  RealDataset data;
  std::vector<TrackingRun> tracking;
  std::vector<GlobalRun> global;
  std::vector<TrackingVariantRun> tracking_variants;  // --ablation only
};

std::string percent(double fraction) { return fixed(100.0 * fraction, 1) + " %"; }

ReportTable maps_table(const std::vector<LogResults>& logs) {
  ReportTable t{std::string(kAssetDir) + "/maps",
                {"log", "raw scans used", "grid cells", "resolution [m]", "free area [m^2]",
                 "referenced scans", "trusted reference (spread <= 0.25 m, 5 deg)",
                 "reference spread p90 [m]", "reference spread p90 [deg]", "map build [s]"},
                {}};
  for (const LogResults& r : logs) {
    const OccupancyGrid& g = r.data.map;
    size_t free = 0;
    for (int8_t c : g.cells) free += c >= 0 && c <= g.free_threshold;
    const size_t referenced =
        static_cast<size_t>(std::count(r.data.referenced.begin(), r.data.referenced.end(), true));
    size_t trusted = 0;
    std::vector<double> spread_m, spread_deg;
    for (size_t i = 0; i < r.data.reference.size(); ++i) {
      trusted += reference_trusted(r.data, i, kReferenceTolerance);
      if (std::isfinite(r.data.reference_spread_m[i])) {
        spread_m.push_back(r.data.reference_spread_m[i]);
        spread_deg.push_back(rad_to_deg(r.data.reference_spread_rad[i]));
      }
    }
    t.rows.push_back(
        {r.data.name, std::to_string(r.data.log.scans.size()),
         std::to_string(g.width) + " x " + std::to_string(g.height), fixed(g.resolution_m, 3),
         fixed(static_cast<double>(free) * g.resolution_m * g.resolution_m, 0),
         std::to_string(referenced),
         percent(static_cast<double>(trusted) /
                 static_cast<double>(std::max<size_t>(1, r.data.reference.size()))),
         fixed(nearest_rank_quantile(spread_m, 0.9), 3),
         fixed(nearest_rank_quantile(spread_deg, 0.9), 2), fixed(r.data.map_build_s, 2)});
  }
  return t;
}

std::vector<std::string> tracking_cells(const std::string& log, const std::string& method,
                                        const TrackingRun& run) {
  const RelationErrors& e = run.relations;
  return {log,
          method,
          percent(run.verified_fraction),
          std::to_string(e.evaluated) + " / " + std::to_string(e.relations),
          percent(e.coverage),
          fixed(e.translation_m.mean, 4),
          fixed(e.translation_m.stddev, 4),
          fixed(rad_to_deg(e.rotation_rad.mean), 3),
          fixed(rad_to_deg(e.rotation_rad.stddev), 3),
          fixed(run.translation_m.mean, 4),
          fixed(run.translation_m.max, 3),
          fixed(run.cpu_ms_per_scan, 3),
          fixed(run.wall_s, 1)};
}

ReportTable tracking_table(const std::vector<LogResults>& logs, bool variants) {
  ReportTable t{
      std::string(kAssetDir) + (variants ? "/tracking_ablation" : "/tracking"),
      {"log", "method", "verified scans", "relation pairs", "coverage", "rel. trans. err mean [m]",
       "rel. trans. err std [m]", "rel. rot. err mean [deg]", "rel. rot. err std [deg]",
       "abs. err mean [m]", "abs. err max [m]", "CPU per scan [ms]", "wall [s]"},
      {}};
  for (const LogResults& r : logs) {
    if (variants) {
      if (!r.tracking.empty() && r.tracking.front().method == RealMethod::kPsoAlm) {
        t.rows.push_back(tracking_cells(r.data.name, "PSO-ALM, default_preset()", r.tracking[0]));
      }
      for (const TrackingVariantRun& v : r.tracking_variants) {
        t.rows.push_back(tracking_cells(r.data.name, "PSO-ALM, " + v.variant, v.run));
      }
    } else {
      for (const TrackingRun& run : r.tracking) {
        t.rows.push_back(tracking_cells(r.data.name, to_string(run.method), run));
      }
    }
  }
  return t;
}

// Success / wrong / no-fix counts and fix statistics of one global run, as cells.
std::vector<std::string> global_cells(const GlobalRun& run);

ReportTable ablation_table(const std::string& log, const std::vector<AblationRow>& rows) {
  ReportTable t{
      std::string(kAssetDir) + "/ablation",
      {"log", "global search", "starts", "success", "wrong fixes", "wrong verified later", "no fix",
       "failed after a correct fix", "scans to fix (median)", "scans to fix (p90)",
       "CPU to fix median [ms]", "CPU to fix p90 [ms]", "fix error median [m]", "wall [s]"},
      {}};
  for (const AblationRow& row : rows) {
    std::vector<std::string> cells = {log, row.variant};
    for (std::string& c : global_cells(row.run)) cells.push_back(std::move(c));
    t.rows.push_back(std::move(cells));
  }
  return t;
}

std::vector<std::string> global_cells(const GlobalRun& run) {
  int success = 0, wrong = 0, later = 0, none = 0, lost = 0;
  std::vector<double> scans, ms, err;
  for (const GlobalTrial& g : run.trials) {
    success += g.success;
    wrong += g.wrong_fix;
    later += g.wrong_later;
    none += !g.fixed;
    lost += g.fixed && !g.wrong_fix && !g.success;
    if (g.fixed) {
      scans.push_back(static_cast<double>(g.scans_to_fix));
      ms.push_back(g.fix_compute_ms);
      err.push_back(g.fix_error_m);
    }
  }
  const double n = static_cast<double>(std::max<size_t>(1, run.trials.size()));
  return {std::to_string(run.trials.size()),
          percent(success / n),
          std::to_string(wrong),
          std::to_string(later),
          std::to_string(none),
          std::to_string(lost),
          fixed(median(scans), 0),
          fixed(nearest_rank_quantile(scans, 0.9), 0),
          fixed(median(ms), 0),
          fixed(nearest_rank_quantile(ms, 0.9), 0),
          fixed(median(err), 3),
          fixed(run.wall_s, 1)};
}

ReportTable global_table(const std::vector<LogResults>& logs) {
  ReportTable t{
      std::string(kAssetDir) + "/global",
      {"log", "method", "starts", "success", "wrong fixes", "wrong verified later", "no fix",
       "failed after a correct fix", "scans to fix (median)", "scans to fix (p90)",
       "CPU to fix median [ms]", "CPU to fix p90 [ms]", "fix error median [m]", "wall [s]"},
      {}};
  for (const LogResults& r : logs) {
    for (const GlobalRun& run : r.global) {
      std::vector<std::string> cells = {r.data.name, to_string(run.method)};
      for (std::string& c : global_cells(run)) cells.push_back(std::move(c));
      t.rows.push_back(std::move(cells));
    }
  }
  return t;
}

Status write_trials_csv(const std::filesystem::path& path, const std::vector<LogResults>& logs) {
  std::ofstream out(path);
  out << "log,method,start_scan,outcome,success,fixed,wrong_fix,wrong_later,scans_to_fix,"
         "fix_compute_ms,fix_error_m,fix_error_deg,correct_after,fix_judged,judged_after\n";
  for (const LogResults& r : logs) {
    for (const GlobalRun& run : r.global) {
      for (const GlobalTrial& g : run.trials) {
        out << r.data.name << ',' << to_string(run.method) << ',' << g.start_scan << ','
            << csv_field(g.outcome) << ',' << g.success << ',' << g.fixed << ',' << g.wrong_fix
            << ',' << g.wrong_later << ',' << g.scans_to_fix << ',' << fixed(g.fix_compute_ms, 1)
            << ',' << fixed(g.fix_error_m, 4) << ',' << fixed(rad_to_deg(g.fix_error_rad), 3) << ','
            << g.correct_after << ',' << g.fix_judged << ',' << g.judged_after << '\n';
      }
    }
  }
  if (!out) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

}  // namespace

Result<RealBenchSummary> run_real_bench(const RealBenchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> names = options.logs;
  if (names.empty())
    names = options.quick ? std::vector<std::string>{"intel"}
                          : std::vector<std::string>{"intel", "aces"};
  GlobalOptions global;
  global.seed = options.seed;
  global.starts = options.starts > 0 ? options.starts : (options.quick ? 3 : 50);
  global.follow_scans =
      options.follow_scans > 0 ? options.follow_scans : (options.quick ? 40 : 200);
  global.max_acquisition_scans = options.max_acquisition_scans > 0 ? options.max_acquisition_scans
                                                                   : (options.quick ? 120 : 300);
  global.config_yaml = options.config_yaml;
  const auto wanted = [&options](RealMethod m) {
    return options.methods.empty() || std::find(options.methods.begin(), options.methods.end(),
                                                to_string(m)) != options.methods.end();
  };
  RealLoadOptions load;
  load.max_scans = options.quick ? options.quick_scans : 0;

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir / kAssetDir, ec);
  if (ec) return make_error(options.out_dir.string() + ": cannot create: " + ec.message());

  // Load every log first, then run every experiment as one task on `jobs` threads
  // (the datasets are read-only; each task owns its localizer and result slot).
  std::vector<LogResults> logs;
  for (const std::string& name : names) {
    Result<RealDataset> data = load_real_dataset(real_dataset_spec(options.data_dir, name), load);
    if (!data.ok()) return make_error(data.error());
    logs.push_back({std::move(data).value(), {}, {}, {}});
  }
  std::vector<std::function<Status()>> tasks;
  for (LogResults& results : logs) {
    const RealDataset& d = results.data;
    results.tracking.reserve(2);  // the tasks hold pointers to their slots
    results.global.reserve(3);
    if (options.tracking) {
      for (RealMethod method : {RealMethod::kPsoAlm, RealMethod::kMcl}) {
        if (!wanted(method)) continue;
        TrackingRun* slot = &results.tracking.emplace_back();
        tasks.push_back([&options, &d, method, slot]() -> Status {
          Progress progress(d.name + " tracking " + to_string(method), d.log.scans.size(),
                            options.progress, options.progress != nullptr);
          Result<TrackingRun> run =
              run_tracking(d, method, options.seed, options.config_yaml, &progress);
          if (!run.ok()) return make_error(d.name + " tracking: " + run.error());
          *slot = std::move(run).value();
          return Status::Ok();
        });
      }
    }
    if (options.tracking && options.ablation && wanted(RealMethod::kPsoAlm)) {
      const std::vector<Variant> variants = tracking_variants();
      results.tracking_variants.resize(variants.size());  // the tasks hold pointers to slots
      for (size_t v = 0; v < variants.size(); ++v) {
        TrackingVariantRun* slot = &results.tracking_variants[v];
        slot->variant = variants[v].name;
        tasks.push_back([&options, &d, slot, yaml = variants[v].yaml]() -> Status {
          Progress progress(d.name + " tracking, " + slot->variant, d.log.scans.size(),
                            options.progress, options.progress != nullptr);
          Result<TrackingRun> run = run_tracking(d, RealMethod::kPsoAlm, options.seed,
                                                 options.config_yaml + "\n" + yaml, &progress);
          if (!run.ok())
            return make_error(d.name + " tracking, " + slot->variant + ": " + run.error());
          slot->run = std::move(run).value();
          return Status::Ok();
        });
      }
    }
    if (options.global) {
      for (RealMethod method : {RealMethod::kPsoAlm, RealMethod::kMcl, RealMethod::kHybrid}) {
        if (!wanted(method)) continue;
        GlobalRun* slot = &results.global.emplace_back();
        tasks.push_back([&options, &d, &global, method, slot]() -> Status {
          Progress progress(d.name + " global " + to_string(method),
                            static_cast<size_t>(global.starts), options.progress,
                            options.progress != nullptr);
          Result<GlobalRun> run = run_global(d, method, global, &progress);
          if (!run.ok()) return make_error(d.name + " global: " + run.error());
          *slot = std::move(run).value();
          return Status::Ok();
        });
      }
    }
  }
  std::vector<AblationRow> ablation;
  GlobalOptions cut = global;
  // The last log: aces, the harder one, in the full run (Intel fixes from every
  // start even with Table 1's swarm).
  const RealDataset* ablation_data = logs.empty() ? nullptr : &logs.back().data;
  if (options.ablation && ablation_data != nullptr) {
    cut.starts = options.ablation_starts > 0 ? options.ablation_starts : (options.quick ? 2 : 25);
    const std::vector<Variant> variants = ablation_variants();
    ablation.resize(variants.size());
    for (size_t v = 0; v < variants.size(); ++v) {
      ablation[v].variant = variants[v].name;
      tasks.push_back([&options, ablation_data, &cut, &ablation, v,
                       yaml = variants[v].yaml]() -> Status {
        GlobalOptions mine = cut;
        mine.config_yaml = options.config_yaml + "\n" + yaml;
        Progress progress((*ablation_data).name + " ablation " + std::to_string(v + 1),
                          static_cast<size_t>(mine.starts), options.progress,
                          options.progress != nullptr);
        Result<GlobalRun> run = run_global((*ablation_data), RealMethod::kPsoAlm, mine, &progress);
        if (!run.ok()) return make_error("ablation '" + ablation[v].variant + "': " + run.error());
        ablation[v].run = std::move(run).value();
        return Status::Ok();
      });
    }
  }
  std::vector<Status> statuses(tasks.size());
  std::atomic<size_t> next{0};
  const auto worker = [&]() {
    for (size_t t = next++; t < tasks.size(); t = next++) statuses[t] = tasks[t]();
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  for (const Status& s : statuses) {
    if (!s.ok()) return make_error(s.error());
  }

  ReportWriter report(options.out_dir);
  report.heading(1, "Real data: tracking and global localization on Intel and ACES");
  report.paragraph(std::string("Written by `psoloc-lab bench real") +
                   (options.quick ? " --quick" : "") + "` (seed " + std::to_string(options.seed) +
                   "). Machine: " + machine_load_line("at the end ") + ".");
  report.paragraph(
      "**Maps.** An occupancy grid (0.05 m, log-odds ray casting) built from each "
      "GMapping-corrected log (`stachniss_gfs_corrected/<log>-corrected.log.gz`), exactly as "
      "`psoloc map build` does, so the map is in the frame of the reference poses. **Logs.** "
      "The raw Kümmerle benchmark logs (`<log>.clf.xz`): real odometry, 180-beam FLASER scans, "
      "the no-return value as range_max. **Reference.** `reference_poses/<log>.gfs_reference.txt` "
      "holds the GMapping pose of the scans GMapping processed only. A scan i between referenced "
      "scans j0 < i < j1 gets the raw odometry extrapolated forward from j0 and backward from "
      "j1, blended by the odometry motion done since j0; their disagreement (the spread) says "
      "how far the odometry can be trusted there (on aces it slips by 5-7 deg in one turn on "
      "the spot). Poses are judged only on scans whose spread is at most half the tolerance "
      "(0.25 m, 5 deg), the trusted column of the maps table; on the others a session only has "
      "to report a pose.");
  report.heading(2, "Maps");
  report.table(maps_table(logs));
  if (options.tracking) {
    report.heading(2, "Tracking");
    report.paragraph(
        "Both methods start at the reference pose of the first scan and are fed the whole log. "
        "PSO-ALM: the default configuration (`default_preset()`) tracking (Algorithm 5 in a +-0.3 "
        "m / +-11.5 deg window, "
        "40 particles x 30 iterations, ALM check, kLost -> global search again). MCL: the "
        "AMCL-class baseline with nav2_amcl's defaults, initial covariance 0.5 m / 15 deg. CPU per "
        "scan: the thread CPU time of process(). Only verified (LOCALIZED) poses count. Relation "
        "error: Kümmerle et al.'s metric over the "
        "relation pairs whose two scans both have a verified pose (coverage = those pairs / all "
        "pairs in the slice). Absolute error: against the reference on the referenced scans. "
        "Target (issue 5): no worse than the GMapping poses themselves (about 0.036 m and 0.42 "
        "deg on Intel) at >= 95 % coverage.");
    report.table(tracking_table(logs, false));
    if (options.ablation) {
      report.paragraph(
          "**Clutter and the tracker's parts.** The same PSO-ALM tracking with one part of "
          "the default configuration (`default_preset()`) removed at a time: the truncated "
          "(robust) fitness against the "
          "paper's plain Eq. (3), the subsampling to 60 beams against all 180, and the motion "
          "prior. People walk through Intel and furniture moved, so these show what each buys "
          "against clutter and what it costs in CPU.");
      report.table(tracking_table(logs, true));
    }
  }
  if (options.global) {
    report.heading(2, "Global localization from anywhere");
    report.paragraph(
        std::to_string(global.starts) +
        " seeded random start scans per log; each start resets "
        "the session (no pose, no hypotheses, seed restored) and feeds the log from there. "
        "Success: the first verified pose is within 0.5 m and 10 deg of the reference and every "
        "one of the next " +
        std::to_string(global.follow_scans) +
        " scans reports a pose within "
        "that tolerance (judged on the scans with a trusted reference, see Reference above). "
        "Wrong fix: the first verified pose is outside it. Wrong verified later: "
        "a verified pose in the follow-up window outside it. No fix: nothing verified within " +
        std::to_string(global.max_acquisition_scans) +
        " scans. CPU to fix: the thread CPU time of the localizer's process() calls (not wall "
        "time: the machine is shared) summed over the scans up to the fix. PSO-ALM and hybrid: "
        "the default configuration (`default_preset()`) global search (free-space seeding, "
        "300-particle ring PSO on the best "
        "seeds, multi-hypothesis ALM over successive scans, restarts every 4 scans; the fix needs "
        "3 independent observations (new viewpoints), a pose pinned down by the scans, 2 searches "
        "after the one that found it and a 1000:1 lead over every rival: "
        "core/localize/global_config.h). MCL: uniform free-space initialization with amcl's 2000 "
        "particles and recovery.");
    report.table(global_table(logs));
    const std::filesystem::path trials = options.out_dir / kAssetDir / "global_trials.csv";
    if (Status s = write_trials_csv(trials, logs); !s.ok()) return make_error(s.error());
    report.paragraph("Every trial: [" + std::string(kAssetDir) + "/global_trials.csv](" +
                     std::string(kAssetDir) + "/global_trials.csv).");
  }
  if (!ablation.empty()) {
    report.heading(2, "What scaling the global search buys");
    report.paragraph(
        "PSO-ALM global localization on " + logs.back().data.name +
        " with parts of the scaled "
        "search removed, same protocol and start scans as above (the first " +
        std::to_string(ablation.front().run.trials.size()) +
        " of them). Every variant keeps the "
        "multi-hypothesis verification, so a weaker search shows up as slower or missing fixes.");
    report.table(ablation_table(logs.back().data.name, ablation));
  }
  if (options.tracking) {
    report.heading(2, "Figures");
    for (const LogResults& r : logs) {
      Result<std::string> map_svg = trajectory_figure_svg(r.data, r.tracking);
      if (!map_svg.ok()) return make_error(map_svg.error());
      report.figure(std::string(kAssetDir) + "/" + r.data.name + "_trajectories.svg",
                    r.data.name + ": map, reference path and verified tracking poses", *map_svg);
      report.figure(std::string(kAssetDir) + "/" + r.data.name + "_error.svg",
                    r.data.name + ": translational error over time (log scale)",
                    error_figure_svg(r.data, r.tracking));
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.paragraph("Wall time of this run: " + fixed(wall_s, 1) + " s.");
  if (Status s = report.finish(); !s.ok()) return make_error(s.error());
  // ReportWriter names its file report.md; this report is real.md.
  RealBenchSummary summary;
  summary.report_path = options.out_dir / "real.md";
  std::filesystem::rename(options.out_dir / "report.md", summary.report_path, ec);
  if (ec) return make_error(summary.report_path.string() + ": " + ec.message());
  summary.wall_s = wall_s;
  for (const auto& entry : std::filesystem::directory_iterator(options.out_dir / kAssetDir)) {
    summary.files.push_back(entry.path());
  }
  summary.files.push_back(summary.report_path);
  return summary;
}

}  // namespace psoloc
