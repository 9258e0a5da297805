#pragma once

// ppfc-sim budget: the error budget of a print. For each scenario,
// controller (as ppfc-sim compare has them) and seed k = 1..N, one run per
// error source:
//
//   none         the scenario with its calibration error zeroed and nothing of the preset
//   calibration  the scenario's own calibration error alone (with the
//                preset's calibration section laid over it, if it has one)
//   <section>    each other top-level section of the preset alone (calibration zeroed)
//   all          the scenario's calibration error and every section of the preset
//
// A run's scenario: the file (controller.kind, the zeroed calibration), then
// the controller's overlay, then the source's sections of the preset, then
// seed=k, then the command line's --overlay and --set. The runs are
// compare's (compare/controller_runs.hpp, a study of the study engine): on
// all cores, kept under DIR/runs/<scenario stem>/<controller>/<source>/seed_<k>/,
// resumed by scenario_hash. Its journal: budget.csv (one row per run); its
// tables, from the typed rows: budget.md (budget/budget_markdown.hpp),
// summary.md and budget.png (budget_report()).

#include <functional>
#include <string>
#include <vector>

#include "budget/budget_markdown.hpp"
#include "compare/controller_runs.hpp"
#include "compare/group_report.hpp"

namespace ppfc::app {

inline constexpr const char* kBudgetCsv = "budget.csv";
inline constexpr const char* kBudgetMd = "budget.md";
inline constexpr const char* kBudgetPng = "budget.png";
inline constexpr const char* kSourceNone = "none";
inline constexpr const char* kSourceCalibration = "calibration";
inline constexpr const char* kSourceAll = "all";

// one error source: its name and what it lays over the scenario
struct BudgetSource {
  std::string name;
  bool zero_calibration = true;       // calibration.translation_mm, rotation_deg = [0, 0, 0]
  std::vector<std::string> sections;  // of the preset
};

// none, calibration, one per other section of the preset in its order, all.
// Throws ScenarioError naming file, line and key: a missing preset, an
// unknown section or key, a top-level key that is not a section (seed:).
std::vector<BudgetSource> budget_sources(const std::string& preset);

struct BudgetOptions : ControllerStudyOptions {
  std::string preset;                                    // a section per error model
  std::vector<BudgetMetric> metrics = budget_metrics();  // the tables of budget.md
};

// every run, then budget.csv, budget.md, summary.md (its text in the
// outcome's summary) and budget.png. Throws
// ScenarioError (a scenario, overlay or preset that does not load) or
// ppfc::Error before anything runs.
StudyOutcome run_budget(const BudgetOptions& options);

// budget.csv's columns: scenario, controller, seed, source, run_dir, then
// every metric of metrics.json but seed and scenario, in its (sorted) order
std::vector<std::string> budget_columns();

// summary.md and budget.png (compare/group_report.hpp): per scenario,
// controller and source the mean and spread over the seeds of the
// skin-frame truth metrics and of the robot's view
GroupReport budget_report();

}  // namespace ppfc::app
