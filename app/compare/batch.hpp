#pragma once

// The runs of ppfc-sim compare and ppfc-sim budget: each run's spec (a
// scenario file, the overrides and overlays laid over it, its seed), every
// spec's scenario resolved before anything runs, the runs on all cores,
// --resume by scenario_hash, and one progress line per finished run.

#include <functional>
#include <string>
#include <vector>

#include "compare/rows.hpp"
#include "scenario/scenario.hpp"

namespace ppfc::app {

// an overlay file laid over a run's scenario: all of it, or only some of its
// top-level sections (apply_overlay)
struct OverlayLayer {
  std::string file;
  std::vector<std::string> sections;  // empty: the whole file
};

// one run to do. Its scenario: the file with `sets` (key.path=value, as
// --set gives them, before the overlays: controller.kind, a zeroed
// calibration), then the overlays in order, then seed = row.seed.
struct RunSpec {
  std::string scenario_file;
  std::vector<std::string> sets;
  std::vector<OverlayLayer> overlays;
  RunRow row;  // its labels and run_dir; the runner fills in metrics or error
};

// the spec's scenario, validated; throws ScenarioError naming what is wrong
Scenario spec_scenario(const RunSpec& spec);

struct BatchOptions {
  std::string out_dir;
  // the batch's table (compare.csv) and what it holds ("a comparison"): a
  // folder that holds it is refused unless resume
  std::string table, table_holds;
  int jobs = 0;  // 0: all cores
  // skip the runs whose metrics.json is there, of the same settings (scenario_hash)
  bool resume = false;
  // called with run_line() of each finished run, from one thread at a time
  std::function<void(const std::string&)> on_run;
  // writes the batch's tables from the rows, the folder still locked
  std::function<void(const std::vector<RunRow>&)> write_tables;
};

struct BatchOutcome {
  int runs = 0;      // by this call
  int skipped = 0;   // already done (--resume)
  int failures = 0;  // runs whose outcome is not "completed", of all
  double wall_time_s = 0;
};

// every spec's scenario first (a bad one throws before any run), then the
// runs not already done, in the specs' order, then write_tables; the rows
// are in the specs' order
std::vector<RunRow> run_batch(const std::vector<RunSpec>& specs, const BatchOptions& options,
                              BatchOutcome& outcome);

// the stems of the scenario files, refusing two of one name (their run
// folders would be the same); command names the command in the message
std::vector<std::string> scenario_stems(const std::vector<std::string>& files,
                                        const std::string& command);

// the progress line of a finished run: "runs/...: completed, tracking rms
// ..., 1.2 s", with the bead's placement where metrics.json has it
std::string run_line(const RunRow& row, double seconds);

}  // namespace ppfc::app
