#pragma once

// Monte-Carlo sweeps: the trials of a SweepSpec run on all cores, one row per
// trial in trials.csv (appended and flushed as each finishes, in trial
// order), summary.json over the finished rows, and sweep.json, the study and
// shard the folder holds (sweep/study.hpp). sweep/merge.hpp joins shards.
//
// The trials are jobs of the study engine (study/study.hpp), whose
// folder rule it follows: a lock file refuses a second process writing into
// the folder, --resume continues it after a crash without redoing the trials
// whose rows are complete (a half-written last row is dropped) if its
// sweep.json is this sweep's and every kept row's scenario_hash is its
// trial's now, and --restart starts it over.

#include <optional>
#include <string>
#include <vector>

#include "scenario/sweep_spec.hpp"
#include "study/study.hpp"
#include "sweep/sweep_analysis.hpp"
#include "sweep/trials_file.hpp"

namespace ppfc::app {

struct SweepOptions {
  std::string out_dir;
  std::optional<int> trials;             // overrides the file's
  std::optional<std::uint64_t> seed;     // overrides the file's
  int jobs = 0;                          // 0: all cores
  int shard_index = 0, shard_count = 1;  // this process runs trials t with t % count == index
  bool resume = false;
  bool restart = false;    // start the folder's trials.csv over
  bool keep_runs = false;  // each trial's run folder under runs/
  bool quiet = false;
};

// runs: trials run by this call; skipped: already in trials.csv (resume);
// failures: trials that did not complete their path, of all; summary:
// summary.md's text; analysis: what the trials say (summary.json's "analysis")
struct SweepOutcome : StudyOutcome {
  SweepAnalysis analysis;
};

SweepOutcome run_sweep(SweepSpec spec, const SweepOptions& options);

// "I/N" as given to --shard; throws ppfc::Error naming the text otherwise
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace ppfc::app
