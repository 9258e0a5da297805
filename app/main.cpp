// ppfc-sim: the testbed's command line.
//
//   ppfc-sim run SCENARIO --out DIR [--set key.path=value ...] [--quiet] [--render]
//                [--video FILE.mp4 [--camera C] [--size WxH] [--fps F] [--speed S]]
//                [--view [--look AZ,EL,DIST] [--screenshot PNG --at SECONDS]]
//   ppfc-sim validate SCENARIO [--overlay FILE ...] [--set ...]
//   ppfc-sim keys
//   ppfc-sim metrics [--json | --markdown [--full]]
//   ppfc-sim sweep SWEEP --out DIR [--trials N] [--jobs J] [--seed S] [--shard I/N]
//                  [--resume] [--keep-runs] [--quiet]
//   ppfc-sim merge DIR... --out DIR [--partial]
//   ppfc-sim render RUN_DIR [--out PNG] [--camera closeup|wide|all] [--size WxH]
//   ppfc-sim render RUN_DIR --video FILE.mp4 [--camera closeup|wide|follow] [--size WxH]
//                   [--fps F] [--speed S] [--quiet]
//   ppfc-sim check [BASELINES] [--only NAME,...] [--junit FILE] [--out DIR] [--set ...] [--jobs J]
//                  [--rewrite] [--quiet]
//   ppfc-sim compare SCENARIO... --controllers paper,plus,clik [--seeds N] [--jobs J]
//                    [--resume] --out DIR [--quiet] [--video [--camera C] [--size WxH] ...]
//   ppfc-sim budget SCENARIO... --preset FILE --controllers paper,plus,clik --seeds N --out DIR
//                   [--jobs J] [--resume] [--quiet]
//   ppfc-sim tune TUNE --out DIR [--resume] [--jobs J] [--max-evaluations N] [--quiet]
//   ppfc-sim view RUN_DIR [--camera closeup|wide|follow] [--look AZ,EL,DIST] [--speed X]
//                 [--screenshot PNG] [--at SECONDS]
//
// Exit codes: 0 success, 1 a run that did not complete, 2 bad input.
// The default baselines and --controllers plus come from
// the data folder (common/data_dir.hpp: PPFC_DATA_DIR, an installed
// <prefix>/share/ppfc, else the source tree); --help names it.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "check/check.hpp"
#include "common/data_dir.hpp"
#include "common/heap.hpp"
#include "compare/budget.hpp"
#include "compare/compare.hpp"
#include "metrics/metric_tables.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"
#include "report/check_report.hpp"
#include "report/sweep_report.hpp"
#include "report/table.hpp"
#include "report/tune_report.hpp"
#include "render/video.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/mujoco_handles.hpp"
#include "sweep/merge.hpp"
#include "sweep/sweep.hpp"
#include "tune/tune.hpp"
#include "video_cli.hpp"
#include "view/view.hpp"
#include "view_cli.hpp"

namespace {

using namespace ppfc::app;

// what building the world found worth saying (a misreading mount, ...)
void print_warnings(const World& w) {
  for (const std::string& warning : w.warnings) {
    std::fprintf(stderr, "%s: warning: %s\n", w.scenario.source_file.c_str(), warning.c_str());
  }
}

// what the scan saw, and the normal noise its plane fits should leave: a
// disk of radius r holds about pi r^2 / s^2 samples at spacing s, and a plane
// fit to N samples of noise sz tilts by sz sqrt(12 / N) / (sqrt(3) r) per axis
void print_scan(const SkinScan& scan, const ScanSection& s) {
  const double n = M_PI * s.normal_radius_mm * s.normal_radius_mm / (s.spacing_mm * s.spacing_mm);
  const double tilt = std::sqrt(2.0) * s.noise_std_mm * std::sqrt(12.0 / n) /
                      (std::sqrt(3.0) * s.normal_radius_mm) * 180.0 / M_PI;
  std::printf(
      "scan: %d samples of %d grid nodes (%d grazing, %d occluded); normals fitted over about "
      "%.0f samples each, about %.2f deg of noise from the depth noise (plane-fit estimate)\n",
      scan.samples, scan.grid_nodes, scan.grazing, scan.occluded, n, tilt);
}

// a study's summary.md as the study wrote it (report/table.hpp), unless quiet
void print_summary(const std::string& dir, bool quiet) {
  if (quiet) return;
  std::ifstream in(std::filesystem::path(dir) / kSummaryMd);
  std::cout << '\n' << in.rdbuf() << std::flush;
}

// what run prints of a finished run
void print_run(const std::string& name, const RunMetrics& m, const std::string& out) {
  std::printf("%s: %s, path %.1f %% printed (coverage %.1f %%), %.1fx real time\n", name.c_str(),
              m.outcome.c_str(), 100 * m.path_completion, 100 * m.path_coverage, m.realtime_factor);
  std::printf(
      "what the robot believes: tracking rms %.4f mm (max %.4f), position rms %.4f mm (floor "
      "%.4f), angle rms %.4f deg, layer height rms %.4f mm (max %.4f), speed along the path "
      "p50 %.2f / max %.2f mm/s, backtrack %.3f mm, solve %.3f ms mean / %.3f p99\n",
      m.tracking_rms_mm, m.tracking_max_mm, m.position_rms_mm, m.position_floor_rms_mm,
      m.angle_rms_deg, m.layer_height_rms_error_mm, m.layer_height_max_error_mm,
      m.speed_along_path_p50_mm_s, m.speed_along_path_max_mm_s, m.backtrack_mm,
      m.solve_time_mean_ms, m.solve_time_p99_ms);
  std::printf("%s\n", truth_text(m).c_str());
  std::printf("%s\n", step_timing_text(m).c_str());
  std::printf("results in %s\n", out.c_str());
  std::fflush(stdout);
}

// ppfc-sim run: one scenario in closed loop
struct RunCommand {
  std::string scenario, out;
  std::vector<std::string> overlays, sets;
  bool quiet = false, render = false, view = false;
  VideoCli video;
  ViewOptions view_options;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("run", "run a scenario in closed loop");
    c->add_option("scenario", scenario, "scenario YAML")->required();
    c->add_option("--out", out, "output folder")->required();
    c->add_option("--overlay", overlays,
                  "lay an overlay file over the scenario before --set (scenarios/tuned/plus.yaml)");
    c->add_option("--set", sets, "override a key: key.path=value (a YAML value)");
    c->add_flag("--quiet", quiet, "no progress on stderr");
    c->add_flag("--render", render, "render the finished run (both cameras)");
    c->add_option("--video", video.file, "render the finished run's video (FILE.mp4)");
    video.add_options(c, "the video's camera: closeup, wide or follow", "the video's WxH pixels");
    CLI::Option* v =
        c->add_flag("--view", view, "show the run live in a window (as ppfc-sim view)");
    add_window_options(c, view_options, "s: the screenshot's moment (default: the run's end)");
    for (const char* o : {"--look", "--screenshot", "--at"}) c->get_option(o)->needs(v);
    c->get_option("--at")->needs(c->get_option("--screenshot"));
    return c;
  }

  int operator()() const {
    // a bad video option or a missing encoder stops before the run
    const VideoOptions vo = video.checked();
    if (!video.file.empty()) find_encoder();
    const Scenario s = compose_scenario(scenario, overlays, sets);
    const World w = build_world(s);
    print_warnings(w);
    const RunOptions options{out, quiet, false, {}};
    const auto report = [&](const RunResult& r) { print_run(s.name, r.metrics, out); };
    const RunResult result =
        view ? run_viewed(w, options, view_options, report) : run_world(w, options);
    if (!view) report(result);
    if (!view_options.screenshot.empty())
      std::printf("saved %s\n", view_options.screenshot.c_str());
    if (render) print_rendered(render_run(out, {}));
    if (!video.file.empty()) {
      VideoOptions o = vo;
      o.quiet = quiet;
      render_video(out, video.file, o);
      print_rendered({video.file});
    }
    return exit_code(result.metrics);
  }
};

// ppfc-sim validate: build everything a run needs, as run builds it, run nothing
struct ValidateCommand {
  std::string scenario;
  std::vector<std::string> overlays, sets;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("validate", "check a scenario without running it");
    c->add_option("scenario", scenario, "scenario YAML")->required();
    c->add_option("--overlay", overlays,
                  "lay an overlay file over the scenario before --set (scenarios/tuned/plus.yaml)");
    c->add_option("--set", sets, "override a key: key.path=value (a YAML value)");
    return c;
  }

  int operator()() const {
    const World w = build_world(compose_scenario(scenario, overlays, sets));
    print_warnings(w);
    if (w.scan) print_scan(*w.scan, w.scenario.scan);
    std::printf("%s: valid; path of %d points, %.1f mm, normals vary by %.1f deg, %.0f mm^2\n",
                scenario.c_str(), w.path.size(), w.path.total_length() * 1e3,
                w.plan.max_normal_variation_deg, w.plan.area_mm2);
    return 0;
  }
};

// ppfc-sim metrics: the metric registry (metrics/metric_facts.hpp)
struct MetricsCommand {
  bool json = false, markdown = false, full = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand(
        "metrics", "list every metric with its unit, direction, gate tolerance and meaning");
    CLI::Option* j = c->add_flag("--json", json, "as JSON (what the scripts read)");
    CLI::Option* m = c->add_flag("--markdown", markdown, "README.md's metric table")->excludes(j);
    c->add_flag("--full", full, "with --markdown: docs/usage.md's table, a row per metric")
        ->needs(m);
    return c;
  }

  int operator()() const {
    if (json) {
      std::cout << metrics_json().dump(2) << "\n";
    } else if (markdown) {
      std::cout << (full ? metrics_full_markdown() : metrics_readme_markdown());
    } else {
      std::cout << metrics_text();
    }
    return 0;
  }
};

// ppfc-sim sweep: Monte-Carlo trials
struct SweepCommand {
  std::string file, out, shard = "0/1";
  int trials = 0, jobs = 0;
  std::uint64_t seed = 0;
  bool resume = false, keep_runs = false, quiet = false;
  CLI::App* cmd = nullptr;

  CLI::App* add(CLI::App& app) {
    cmd = app.add_subcommand("sweep", "Monte-Carlo trials over scenario keys");
    cmd->add_option("sweep", file, "sweep YAML (scenarios/sweeps/)")->required();
    cmd->add_option("--out", out, "output folder")->required();
    cmd->add_option("--trials", trials, "number of trials (default: the file's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--jobs", jobs, "parallel trials (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", seed, "sweep seed (default: the file's)");
    cmd->add_option("--shard", shard, "run only trials t with t % N == I")->capture_default_str();
    cmd->add_flag("--resume", resume, "continue the sweep already in --out");
    cmd->add_flag("--keep-runs", keep_runs, "keep each trial's run folder");
    cmd->add_flag("--quiet", quiet, "no progress on stderr");
    return cmd;
  }

  int operator()() const {
    const SweepSpec spec = load_sweep(file);
    SweepOptions o;
    o.out_dir = out;
    if (cmd->count("--trials")) o.trials = trials;
    if (cmd->count("--seed")) o.seed = seed;
    o.jobs = jobs;
    std::tie(o.shard_index, o.shard_count) = parse_shard(shard);
    o.resume = resume;
    o.keep_runs = keep_runs;
    o.quiet = quiet;
    const SweepOutcome r = run_sweep(spec, o);
    std::printf("%s: %d trials run, %d already done, %d failed in %s/trials.csv, %.1f s\n",
                spec.name.c_str(), r.trials_run, r.trials_skipped, r.failures, out.c_str(),
                r.wall_time_s);
    std::printf("summary in %s/%s, histograms in %s/%s\n", out.c_str(), kSummaryMd, out.c_str(),
                kSweepPng);
    print_summary(out, quiet);
    return r.failures == 0 ? 0 : 1;
  }
};

// ppfc-sim merge: the shard folders of one study into one
struct MergeCommand {
  std::vector<std::string> dirs;
  std::string out;
  bool partial = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("merge", "merge the shard folders of one sweep");
    c->add_option("dirs", dirs, "shard folders (or merged ones)")->required();
    c->add_option("--out", out, "merged folder")->required();
    c->add_flag("--partial", partial,
                "merge although shards or trials are missing (summary.json lists them)");
    c->footer(
        "Refused with exit code 2, before anything is written: a folder without trials.csv\n"
        "or sweep.json, folders of different studies (sweep file bytes, seed, trial count,\n"
        "shard count, trial 0's scenario), a shard given twice, and, without --partial, a\n"
        "missing shard or a shard that did not finish.");
    return c;
  }

  int operator()() const {
    const MergeOutcome m = merge_sweeps(dirs, out, partial);
    std::printf("merged %zu folder%s into %s: %d of %d trials of %s\n", dirs.size(),
                dirs.size() == 1 ? "" : "s", out.c_str(), m.trials, m.study.trials,
                describe(m.study).c_str());
    if (!m.missing.empty()) std::printf("partial: %s\n", m.missing.c_str());
    return 0;
  }
};

// ppfc-sim check: the regression gate
struct CheckCommand {
  std::string baselines;  // empty: the data folder's
  std::string junit, out;
  CheckOptions o;
  bool rewrite = false, quiet = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c = app.add_subcommand("check", "the regression gate on the error metrics");
    c->add_option(
        "baselines", baselines,
        "baselines file (default: the data folder's scenarios/regression/baselines.yaml)");
    c->add_option("--only", o.only, "run only these scenarios of the file, comma separated")
        ->delimiter(',');
    c->add_option("--junit", junit, "write JUnit XML for CI dashboards");
    c->add_option("--out", out, "write check.csv, summary.md and check.png into this folder");
    c->add_option("--set", o.sets, "override a key in every scenario (experiments)");
    c->add_option("--jobs", o.jobs, "parallel scenarios (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--rewrite", rewrite,
                "replace the baselines with this run's values (scripts/rebaseline.sh)");
    c->add_flag("--quiet", quiet, "no progress on stderr");
    return c;
  }

  int operator()() {
    const std::string file =
        baselines.empty() ? data_dir() + "/scenarios/regression/baselines.yaml" : baselines;
    if (!quiet) {
      o.on_scenario = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    }
    const CheckResult r = run_check(file, o);
    std::cout << check_table(r);
    if (!junit.empty()) write_junit(r, junit);
    if (!out.empty()) {
      write_check_files(r, out);
      std::printf("%s/%s, %s/%s, %s/%s\n", out.c_str(), kCheckCsv, out.c_str(), kSummaryMd,
                  out.c_str(), kCheckPng);
    }
    if (!rewrite) return r.passed ? 0 : 1;
    rewrite_baselines(file, r);
    std::printf("rewrote %s\n", file.c_str());
    return 0;
  }
};

// compare's and budget's end: their runs' line, their files, their summary
template <typename Options, typename Run>
int run_batch(const char* what, Options& o, Run run, const char* csv, const char* md,
              const char* png, bool quiet) {
  o.data_dir = data_dir();
  if (!quiet) {
    o.on_run = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  }
  const BatchOutcome r = run(o);
  const char* dir = o.out_dir.c_str();
  std::printf(
      "%s: %d runs, %d already done, %d not completed, %.1f s; %s/%s, %s/%s, %s/%s, %s/%s\n", what,
      r.runs, r.skipped, r.failures, r.wall_time_s, dir, csv, dir, md, dir, kSummaryMd, dir, png);
  print_summary(o.out_dir, quiet);
  return r.failures == 0 ? 0 : 1;
}

// ppfc-sim compare: controllers side by side over scenarios and seeds
struct CompareCommand {
  CompareOptions o;
  bool quiet = false, videos = false;
  VideoCli video;

  CLI::App* add(CLI::App& app) {
    CLI::App* c =
        app.add_subcommand("compare", "controllers side by side over scenarios and seeds");
    c->add_option("scenarios", o.scenarios, "scenario YAML files")->required();
    c->add_option("--controllers", o.controllers,
                  "paper, plus, clik or overlay .yaml files, comma separated")
        ->required()
        ->delimiter(',');
    c->add_option("--seeds", o.seeds, "seeds 1..N of each pair")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    c->add_option("--jobs", o.jobs, "parallel runs (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--resume", o.resume, "keep the runs already in --out");
    c->add_option("--out", o.out_dir, "output folder")->required();
    c->add_flag("--quiet", quiet, "no progress on stderr");
    c->add_flag("--video", videos,
                "a video per scenario and seed, the controllers side by side: DIR/videos/");
    video.options.width = 640;  // each tile's
    video.options.height = 480;
    video.add_options(c, "the videos' camera: closeup, wide or follow", "each tile's WxH pixels");
    return c;
  }

  int operator()() {
    const VideoOptions vo = video.checked();  // before the runs
    if (videos) find_encoder();
    const int code =
        run_batch("compare", o, run_compare, kCompareCsv, kCompareMd, kComparePng, quiet);
    if (videos) render_compare_videos(o, vo, quiet);
    return code;
  }
};

// ppfc-sim budget: the error budget of a print, one error source at a time
struct BudgetCommand {
  BudgetOptions o;
  bool quiet = false;

  CLI::App* add(CLI::App& app) {
    CLI::App* c =
        app.add_subcommand("budget", "the error budget of a print: each error source alone");
    c->footer(
        "Error sources, each run for every scenario, controller and seed k = 1..N:\n"
        "  none         the calibration error zeroed, nothing of the preset\n"
        "  calibration  the scenario's calibration error alone (the preset's calibration:\n"
        "               section laid over it, if it has one)\n"
        "  <section>    each other top-level section of the preset alone, calibration zeroed\n"
        "  all          the scenario's calibration error and every section of the preset\n"
        "A run's scenario: the file (with controller.kind, and the calibration zeroed where\n"
        "the source says so), then the controller's overlay, then the source's sections of\n"
        "the preset, then seed=k.\n"
        "Writes DIR/runs/<scenario>/<controller>/<source>/seed_<k>/, budget.csv (one row per\n"
        "run), budget.md (per metric, the mean and worst seed per source and controller, the\n"
        "dominant source), summary.md (per scenario, controller and source the mean and std\n"
        "over the seeds, as printed at the end) and budget.png (their bars).\n"
        "Exit 0 when every run completed, 1 when one did not, 2 on bad input (a preset with\n"
        "an unknown section or key, a missing preset, an unknown controller), before any run.");
    c->add_option("scenarios", o.scenarios, "scenario YAML files")->required();
    c->add_option("--preset", o.preset,
                  "overlay YAML with a section per error model (scenarios/realism/lab.yaml)")
        ->required();
    c->add_option("--controllers", o.controllers,
                  "paper, plus, clik or overlay .yaml files, comma separated")
        ->required()
        ->delimiter(',');
    c->add_option("--seeds", o.seeds, "seeds 1..N of each source")
        ->required()
        ->check(CLI::PositiveNumber);
    c->add_option("--out", o.out_dir, "output folder")->required();
    c->add_option("--jobs", o.jobs, "parallel runs (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    c->add_flag("--resume", o.resume, "keep the runs already in --out");
    c->add_flag("--quiet", quiet, "no progress on stderr");
    return c;
  }

  int operator()() {
    return run_batch("budget", o, run_budget, kBudgetCsv, kBudgetMd, kBudgetPng, quiet);
  }
};

// ppfc-sim tune: NLopt on scenario keys against the metrics of runs
struct TuneCommand {
  std::string file;
  TuneRunOptions o;
  int max_evaluations = 0;
  CLI::App* cmd = nullptr;

  CLI::App* add(CLI::App& app) {
    cmd = app.add_subcommand("tune", "tune scenario keys (gains) on the metrics of runs");
    cmd->add_option("tune", file, "tune YAML (scenarios/tune/)")->required();
    cmd->add_option("--out", o.out_dir, "output folder")->required();
    cmd->add_flag("--resume", o.resume, "replay DIR/history.csv and continue");
    cmd->add_option("--jobs", o.jobs, "parallel runs in an evaluation (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-evaluations", max_evaluations, "evaluations (default: the file's)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--quiet", o.quiet, "no progress on stderr");
    return cmd;
  }

  int operator()() {
    const TuneSpec spec = load_tune(file);
    if (cmd->count("--max-evaluations")) o.max_evaluations = max_evaluations;
    const TuneOutcome r = run_tune(spec, o);
    std::printf(
        "%s: %d evaluations (%d replayed), %s; best: evaluation %d, objective %.6g (%s); "
        "%.1f s, %.1f s per evaluation\n",
        spec.name.c_str(), r.evaluations, r.replayed, r.stop.c_str(), r.best, r.best_objective,
        r.best_feasible ? "feasible" : "infeasible", r.wall_time_s, r.wall_time_per_evaluation_s);
    std::printf("results in %s/%s, %s/%s\n", o.out_dir.c_str(), kHistoryFile, o.out_dir.c_str(),
                r.best_feasible ? kTunedFile : kTuneJsonFile);
    std::printf("summary in %s/%s, picture in %s/%s\n", o.out_dir.c_str(), kSummaryMd,
                o.out_dir.c_str(), kTunePng);
    print_summary(o.out_dir, o.quiet);
    return r.best_feasible ? 0 : 1;
  }
};

}  // namespace

int main(int argc, char** argv) {
  ppfc::app::keep_freed_memory();
  CLI::App app{"ppfc-sim: the PPFC testbed (MuJoCo Panda printing on a deformed skin)"};
  app.require_subcommand(1);
  app.footer([] {
    try {
      return "Data folder (scenes, assets, scenarios, scripts): " + data_dir();
    } catch (const ppfc::Error& e) {
      return std::string(e.what());
    }
  });
  RunCommand run;
  ValidateCommand validate;
  RenderCommand render;
  MetricsCommand metrics;
  ViewCommand view;
  SweepCommand sweep;
  MergeCommand merge;
  CheckCommand check;
  CompareCommand compare;
  BudgetCommand budget;
  TuneCommand tune;
  const std::vector<std::pair<CLI::App*, std::function<int()>>> commands = {
      {run.add(app), std::cref(run)},
      {render.add(app), std::cref(render)},
      {view.add(app), std::cref(view)},
      {validate.add(app), std::cref(validate)},
      {app.add_subcommand("keys", "list every scenario key with its type and unit"),
       [] {
         std::cout << describe_schema();
         return 0;
       }},
      {metrics.add(app), std::cref(metrics)},
      {sweep.add(app), std::cref(sweep)},
      {merge.add(app), std::cref(merge)},
      {check.add(app), std::ref(check)},
      {compare.add(app), std::ref(compare)},
      {budget.add(app), std::ref(budget)},
      {tune.add(app), std::ref(tune)},
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad option is bad input
    return app.exit(e) == 0 ? 0 : 2;
  }
  install_mujoco_error_handler();
  try {
    for (const auto& [command, action] : commands) {
      if (*command) return action();
    }
  } catch (const ppfc::Error& e) {
    std::fprintf(stderr, "ppfc-sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppfc-sim: unexpected error: %s\n", e.what());
    return 2;
  }
  return 0;
}
