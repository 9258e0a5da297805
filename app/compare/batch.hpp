#pragma once

// The runs of ppfc-sim compare and ppfc-sim budget as jobs of the batch
// engine (batch/study_table.hpp): each run's spec, every spec's scenario
// composed before anything runs, the study's table (compare.csv, budget.csv)
// appended as runs finish and resumed by scenario_hash, and one progress
// line per finished run.

#include <functional>
#include <string>
#include <vector>

#include "batch/study_table.hpp"
#include "compare/rows.hpp"

namespace ppfc::app {

// one run to do: its job (batch/jobs.hpp: the scenario file, the layers that
// make it this controller's and this error source's, the command line's
// --overlay and --set, its seed) and its row's labels and run_dir; the runner
// fills in metrics or error
struct RunSpec {
  JobSpec job;
  RunRow row;
};

struct BatchOptions {
  std::string out_dir;
  // the batch's table (compare.csv), what the folder holds ("comparison") and
  // the table's label columns (scenario, controller, seed, run_dir)
  std::string table, kind;
  std::vector<std::string> labels;
  int jobs = 0;  // 0: all cores
  // the folder rule of batch/study_table.hpp: continue the runs already in
  // the table, or start it over
  bool resume = false, restart = false;
  // called with run_line() of each finished run, from one thread at a time
  std::function<void(const std::string&)> on_run;
  // writes the batch's other tables from the rows, the folder still locked
  std::function<void(const std::vector<RunRow>&)> write_tables;
};

using BatchOutcome = StudyOutcome;

// what compare and budget are both given: the scenarios, the controllers,
// the seeds, the folder and how to treat what it holds
struct ControllerStudyOptions {
  std::vector<std::string> scenarios;    // scenario files
  std::vector<std::string> controllers;  // names, as resolve_controllers takes them
  int seeds = 5;                         // seed k = 1..seeds
  int jobs = 0;                          // 0: all cores
  // the folder rule of batch/study_table.hpp: keep the runs already in the
  // study's table (of the same scenario_hash), or start it over
  bool resume = false, restart = false;
  // --overlay and --set, laid over every run after what the study lays over it
  std::vector<std::string> overlays, sets;
  std::string out_dir;
  std::string data_dir;  // holds scenarios/tuned/plus.yaml (common/data_dir.hpp)
  // called with one line per finished run, from one thread at a time
  std::function<void(const std::string&)> on_run;
};

// every spec's scenario first (a bad one throws before any run), then the
// study of batch/study_table.hpp, then write_tables; the rows are in the
// specs' order, their metrics read back from the table's cells
std::vector<RunRow> run_batch(const std::vector<RunSpec>& specs, const BatchOptions& options,
                              BatchOutcome& outcome);

// the stems of the scenario files, refusing two of one name (their run
// folders would be the same); command names the command in the message
std::vector<std::string> scenario_stems(const std::vector<std::string>& files,
                                        const std::string& command);

// the progress line of a finished run: "runs/...: completed, tracking rms
// ..., bead placement rms ..., on target ..., 1.2 s"
std::string run_line(const RunRow& row, double seconds);

}  // namespace ppfc::app
