#include <cstdio>
#include <memory>

#include "cli/command.hpp"
#include "common/data_dir.hpp"
#include "report/table.hpp"
#include "tune/tune.hpp"
#include "tune/tune_report.hpp"

namespace ppfc::app::cli {

namespace {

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
    print_summary(r.summary, o.quiet);
    return r.best_feasible ? 0 : 1;
  }
};

}  // namespace

std::vector<Command> tune_commands(CLI::App& app) {
  const auto tune = std::make_shared<TuneCommand>();
  return {{tune->add(app), [tune] { return (*tune)(); }}};
}

}  // namespace ppfc::app::cli
