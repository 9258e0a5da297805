#pragma once

// The runs of ppfc-sim compare and ppfc-sim budget, a study of the study
// engine (study/study.hpp): each run's spec, every spec's scenario composed
// before anything runs, the journal (compare.csv, budget.csv) appended as
// runs finish and resumed by scenario_hash, one progress line per finished
// run, and the study's end (its tables) made from the typed rows.

#include <functional>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace ppfc::app {

// the labels of one run: the cells before its metrics in the journal
struct RunLabels {
  std::string scenario;  // the file's stem
  std::string controller;
  std::string source;  // budget's error source ("" in compare)
  int seed = 0;
  std::string run_dir;  // relative to the study's folder
};

// one run to do: its job (study/jobs.hpp: the scenario file, the layers that
// make it this controller's and this error source's, the command line's
// --overlay and --set, its seed) and its labels
struct RunSpec {
  JobSpec job;
  RunLabels labels;
};

struct ControllerRunsOptions {
  std::string out_dir;
  // the journal (compare.csv), what the folder holds ("comparison") and the
  // label columns (scenario, controller, seed, run_dir)
  std::string journal, kind;
  std::vector<std::string> labels;
  int jobs = 0;  // 0: all cores
  // the folder rule of study/study.hpp: continue the runs already in the
  // journal, or start it over
  bool resume = false, restart = false;
  // called with run_line() of each finished run, from one thread at a time
  std::function<void(const std::string&)> on_run;
  // writes the study's tables from its rows, the folder still locked; returns summary.md's text
  std::function<std::string(const StudyRows&)> write_tables;
};

// what compare and budget are both given: the scenarios, the controllers,
// the seeds, the folder and how to treat what it holds
struct ControllerStudyOptions {
  std::vector<std::string> scenarios;    // scenario files
  std::vector<std::string> controllers;  // names, as resolve_controllers takes them
  int seeds = 5;                         // seed k = 1..seeds
  int jobs = 0;                          // 0: all cores
  // the folder rule of study/study.hpp: keep the runs already in the
  // study's journal (of the same scenario_hash), or start it over
  bool resume = false, restart = false;
  // --overlay and --set, laid over every run after what the study lays over it
  std::vector<std::string> overlays, sets;
  std::string out_dir;
  std::string data_dir;  // holds scenarios/tuned/plus.yaml (common/data_dir.hpp)
  // called with one line per finished run, from one thread at a time
  std::function<void(const std::string&)> on_run;
};

// run_controller_study's options for the study o describes: its journal,
// what the folder holds (for messages) and its label columns
ControllerRunsOptions runs_options(const ControllerStudyOptions& o, const std::string& journal,
                                   const std::string& kind, const std::vector<std::string>& labels);

// every spec's scenario first (a bad one throws before any run), then the
// study of study/study.hpp, then write_tables (its text in outcome.summary)
StudyOutcome run_controller_study(const std::vector<RunSpec>& specs,
                                  const ControllerRunsOptions& options);

// the stems of the scenario files, refusing two of one name (their run
// folders would be the same); command names the command in the message
std::vector<std::string> scenario_stems(const std::vector<std::string>& files,
                                        const std::string& command);

// the progress line of a finished run: "runs/...: completed, tracking rms
// ..., bead placement rms ..., on target ..., 1.2 s"
std::string run_line(const std::string& run_dir, const StudyRow& row);

}  // namespace ppfc::app
