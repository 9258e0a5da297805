#pragma once

// ppfc-sim tune: the optimiser (tune/optimizer.hpp) on the scenario keys of a
// tune file, each evaluation every (scenario, seed) run on all cores.
//
// DIR/history.csv   one row per evaluation, appended and flushed as each
//                   finishes: evaluation, the parameters (%.17g), objective,
//                   feasible, violation, the recorded metrics
// DIR/tuned.yaml    the best feasible point as a scenario overlay (set: keys
//                   included), rewritten atomically when the best improves
// DIR/tune.json     best objective and point, evaluation count, wall time,
//                   the best point's runs and their metrics
// DIR/tune_spec.json  what the history was made by (refuses another tune)
// DIR/summary.md, DIR/tune.png  the evaluations' summary and picture
//                   (tune/tune_report.hpp), when the tune ends
//
// --resume replays the complete rows of history.csv (the optimiser is
// deterministic, so it asks for the same points in the same order; a point
// that differs stops with an error) and continues; a half-written last row
// is dropped. A FolderLock keeps a second process out of DIR.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tune/history.hpp"
#include "tune/optimizer.hpp"
#include "tune/score.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {

inline constexpr const char* kTunedFile = "tuned.yaml";
inline constexpr const char* kTuneJsonFile = "tune.json";

struct TuneRunOptions {
  std::string out_dir;
  std::optional<int> max_evaluations;  // overrides the file's
  int jobs = 0;                        // parallel runs in an evaluation; 0: all cores
  bool resume = false;                 // replay history.csv and continue (tune/history.hpp)
  bool restart = false;                // start history.csv over
  bool quiet = false;
};

// one evaluation: its score and the runs it is made of
struct PointResult {
  Evaluation evaluation;
  std::vector<TuneRun> runs;  // one per (scenario, seed)
};
using PointEvaluator = std::function<PointResult(const std::vector<double>& values)>;

struct TuneOutcome {
  int evaluations = 0;  // in history.csv
  int replayed = 0;     // from an earlier call (--resume)
  int best = -1;        // evaluation index of the best point
  double best_objective = 0;
  bool best_feasible = false;
  std::string stop;
  double wall_time_s = 0;
  double wall_time_per_evaluation_s = 0;  // of the evaluations this call ran
  std::string summary;                    // summary.md's text (the command prints it)
};

// every (scenario, seed) run at these parameter values, jobs of the study
// engine on `jobs` threads
PointResult evaluate_point(const TuneSpec& spec, const std::vector<double>& values, int jobs);

// the tune into a folder with any evaluator (the simulator's in run_tune)
TuneOutcome tune_folder(const TuneSpec& spec, const Bounds& bounds, const PointEvaluator& evaluate,
                        const TuneRunOptions& options);

// the tune with the simulator: tune_folder(spec, tune_bounds(spec), evaluate_point)
TuneOutcome run_tune(const TuneSpec& spec, const TuneRunOptions& options);

}  // namespace ppfc::app
