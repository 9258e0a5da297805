#pragma once

// ppfc-sim compare: every (scenario, controller, seed) triple in closed loop
// on all cores, each run's folder kept under DIR/runs/<scenario stem>/
// <controller>/seed_<k>/, and their tables: compare.csv (one row per run),
// compare.md (one row per scenario and controller over the seeds, and which
// controller is best where), summary.md and compare.png (compare_report()),
// all from the study's typed rows (study/study_row.hpp).
//
// Controllers: paper (the scenario as given, controller.kind=ppfc), clik
// (controller.kind=clik), plus (the PPFC with scenarios/tuned/plus.yaml laid
// over it), or the path of any overlay .yaml (named by its stem). The runs
// themselves are compare/controller_runs.hpp's (a study of the study
// engine), shared with ppfc-sim budget (app/budget/).

#include <functional>
#include <string>
#include <vector>

#include "compare/controller_runs.hpp"
#include "compare/group_report.hpp"

namespace ppfc::app {

inline constexpr const char* kCompareCsv = "compare.csv";
inline constexpr const char* kCompareMd = "compare.md";
inline constexpr const char* kComparePng = "compare.png";

struct CompareController {
  std::string name;
  std::string kind = "ppfc";  // controller.kind, forced before the overlay
  std::string overlay;        // "" or an overlay file laid over the scenario
};

// the run spec of one (scenario file, controller, seed): controller.kind,
// then the controller's overlay (its layers), then seed; labels and run_dir
// unset
RunSpec controller_spec(const std::string& scenario_file, const CompareController& controller,
                        int seed);

// the controllers of --controllers (an overlay file's name resolves against
// the working directory); data_dir holds scenarios/tuned/plus.yaml.
// Throws ppfc::Error naming an unknown or repeated name and the valid ones.
std::vector<CompareController> resolve_controllers(const std::vector<std::string>& names,
                                                   const std::string& data_dir);

struct CompareOptions : ControllerStudyOptions {};

using CompareOutcome = StudyOutcome;

// every run, compare.csv appended as each finishes, then compare.md, summary.md
// (its text in the outcome's summary) and compare.png. Throws
// ScenarioError (a scenario or overlay that does not load) or ppfc::Error
// before anything runs.
CompareOutcome run_compare(const CompareOptions& options);

// a run's folder under DIR: runs/<scenario stem>/<controller>/seed_<k>
std::string compare_run_dir(const std::string& stem, const std::string& controller, int seed);

// the runs of one scenario and seed, one per controller in --controllers'
// order (for their side-by-side video)
struct CompareGroup {
  std::string name;                                // <scenario stem>_seed_<k>
  std::vector<std::string> controllers, run_dirs;  // run_dirs under DIR
};
std::vector<CompareGroup> compare_groups(const CompareOptions& options);

// compare.csv's columns: scenario, controller, seed, run_dir, then every
// metric of metrics.json but seed and scenario, in its (sorted) order
std::vector<std::string> compare_columns();

// summary.md and compare.png (compare/group_report.hpp): per scenario and
// controller the mean and spread over the seeds of the errors
GroupReport compare_report();

}  // namespace ppfc::app
