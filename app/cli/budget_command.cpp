#include <memory>

#include "budget/budget.hpp"
#include "cli/command.hpp"
#include "cli/study_cli.hpp"

namespace ppfc::app::cli {

namespace {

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
    prepare_controller_study(o, flags);
    return end_controller_study("budget", run_budget(o), o.out_dir, kBudgetCsv, kBudgetMd,
                                kBudgetPng, flags.quiet);
  }
};

}  // namespace

std::vector<Command> budget_commands(CLI::App& app) {
  const auto budget = std::make_shared<BudgetCommand>();
  return {{budget->add(app), [budget] { return (*budget)(); }}};
}

}  // namespace ppfc::app::cli
