#include <cstdio>
#include <memory>

#include "cli/command.hpp"
#include "cli/video_cli.hpp"
#include "common/data_dir.hpp"
#include "compare/budget.hpp"
#include "compare/compare.hpp"
#include "render/video.hpp"
#include "report/table.hpp"
#include "report/tune_report.hpp"
#include "tune/tune.hpp"

namespace ppfc::app::cli {

namespace {

// compare's and budget's end: their runs' line, their table files, their summary
template <typename Options, typename Run>
int end_batch(const char* what, Options& o, Run run, const char* csv, const char* md,
              const char* png, const ScenarioFlags& flags) {
  o.data_dir = data_dir();
  o.overlays = flags.overlays;
  o.sets = flags.sets;
  if (!flags.quiet) {
    o.on_run = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  }
  const BatchOutcome r = run(o);
  const char* dir = o.out_dir.c_str();
  std::printf(
      "%s: %d runs, %d already done, %d not completed, %.1f s; %s/%s, %s/%s, %s/%s, %s/%s\n", what,
      r.runs, r.skipped, r.failures, r.wall_time_s, dir, csv, dir, md, dir, kSummaryMd, dir, png);
  print_summary(o.out_dir, flags.quiet);
  return r.failures == 0 ? 0 : 1;
}

// ppfc-sim compare: controllers side by side over scenarios and seeds
struct CompareCommand {
  CompareOptions o;
  ScenarioFlags flags;
  bool videos = false;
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
    c->add_flag("--restart", o.restart, "run every run again, the table in --out started over");
    c->add_option("--out", o.out_dir, "output folder")->required();
    add_scenario_flags(c, flags);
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
        end_batch("compare", o, run_compare, kCompareCsv, kCompareMd, kComparePng, flags);
    if (videos) render_compare_videos(o, vo, flags.quiet);
    return code;
  }
};

// ppfc-sim budget: the error budget of a print, one error source at a time
struct BudgetCommand {
  BudgetOptions o;
  ScenarioFlags flags;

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
    c->add_flag("--restart", o.restart, "run every run again, the table in --out started over");
    add_scenario_flags(c, flags);
    return c;
  }

  int operator()() {
    return end_batch("budget", o, run_budget, kBudgetCsv, kBudgetMd, kBudgetPng, flags);
  }
};

// ppfc-sim tune: NLopt on scenario keys against the metrics of runs
struct TuneCommand {
  std::string file;
  TuneRunOptions o;
  ScenarioFlags flags;
  int max_evaluations = 0;
  CLI::App* cmd = nullptr;

  CLI::App* add(CLI::App& app) {
    cmd = app.add_subcommand("tune", "tune scenario keys (gains) on the metrics of runs");
    cmd->add_option("tune", file, "tune YAML (scenarios/tune/)")->required();
    cmd->add_option("--out", o.out_dir, "output folder")->required();
    cmd->add_flag("--resume", o.resume, "replay DIR/history.csv and continue");
    cmd->add_flag("--restart", o.restart, "start DIR/history.csv over");
    cmd->add_option("--jobs", o.jobs, "parallel runs in an evaluation (default: all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-evaluations", max_evaluations, "evaluations (default: the file's)")
        ->check(CLI::PositiveNumber);
    add_scenario_flags(cmd, flags);
    return cmd;
  }

  int operator()() {
    const std::string data = data_dir();  // before the runs: a bad PPFC_DATA_DIR stops here
    TuneSpec spec = load_tune(file);
    spec.command_line_overlays = flags.overlays;
    spec.command_line_sets = flags.sets;
    o.quiet = flags.quiet;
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

std::vector<Command> batch_commands(CLI::App& app) {
  const auto compare = std::make_shared<CompareCommand>();
  const auto budget = std::make_shared<BudgetCommand>();
  const auto tune = std::make_shared<TuneCommand>();
  return {{compare->add(app), [compare] { return (*compare)(); }},
          {budget->add(app), [budget] { return (*budget)(); }},
          {tune->add(app), [tune] { return (*tune)(); }}};
}

}  // namespace ppfc::app::cli
