#include "sweep/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "ppfc/error.hpp"
#include "report/sweep_report.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sweep/study.hpp"
#include "sweep/trials_file.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t used_i = 0, used_n = 0;
      const int i = std::stoi(text.substr(0, slash), &used_i);
      const int n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_i == slash && used_n == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) {
        return {i, n};
      }
    }
  } catch (const std::exception&) {
  }
  throw Error("--shard: expected I/N with 0 <= I < N (for example 0/4), found '" + text + "'");
}

namespace {

// trials.csv's columns for this sweep
std::vector<std::string> trials_header(const SweepSpec& spec) {
  std::vector<std::string> header = {"trial", "seed"};
  for (const std::string& c : parameter_columns(spec)) header.push_back(c);
  for (const std::string& c : metric_columns()) header.push_back(c);
  return header;
}

// starts trials.csv in dir, or, with --resume, checks that the folder holds
// this very sweep and drops a half-written last row; the trials done already
std::set<int> open_trials_file(const SweepSpec& spec, const SweepOptions& o, const fs::path& dir,
                               const std::vector<std::string>& header) {
  const fs::path trials_file = dir / kTrialsFile, identity_file = dir / kStudyFile;
  const json identity = shard_record(spec, o.shard_index, o.shard_count);
  std::set<int> done;
  if (fs::exists(trials_file) && fs::file_size(trials_file) > 0) {
    if (!o.resume) {
      throw Error(dir.string() + " already holds a sweep (" + trials_file.string() +
                  "); --resume continues it, or choose another --out");
    }
    if (fs::exists(identity_file)) {
      std::ifstream in(identity_file);
      const json before = json::parse(in, nullptr, false);
      if (!continues(before, identity)) {
        throw Error(dir.string() + " holds another sweep (" + identity_file.string() +
                    " differs: " + before.dump() + "); choose another --out");
      }
    }
    const TrialsFile existing = read_trials(trials_file);
    if (existing.header != header) {
      throw Error(trials_file.string() + ": its columns differ from this sweep's");
    }
    for (const auto& row : existing.rows) done.insert(std::stoi(row[0]));
    fs::resize_file(trials_file, existing.complete_bytes);
  } else {
    write_file_atomically(trials_file.string(), csv_row(header) + "\n");
  }
  write_file_atomically(identity_file.string(), identity.dump(2) + "\n");
  return done;
}

// one trial's row: its draw, then its run's metrics, or why it could not run
std::string trial_row(const SweepSpec& spec, int trial, const SweepOptions& o,
                      const fs::path& dir) {
  const TrialDraw draw = draw_trial(spec, trial);
  std::vector<std::string> cells = {std::to_string(trial), ""};
  cells.insert(cells.end(), draw.cells.begin(), draw.cells.end());
  try {
    const Scenario s = trial_scenario(spec, draw);
    cells[1] = std::to_string(s.seed);
    RunOptions options;
    options.quiet = true;
    if (o.keep_runs) {
      char name[32];
      std::snprintf(name, sizeof name, "trial_%06d", trial);
      options.out_dir = (dir / "runs" / name).string();
    }
    const std::vector<std::string> m = metric_cells(run_world(build_world(s), options).metrics);
    cells.insert(cells.end(), m.begin(), m.end());
  } catch (const std::exception& e) {
    // its metrics stay empty
    for (const std::string& column : metric_columns()) {
      cells.push_back(column == "outcome" ? std::string("error: ") + e.what() : "");
    }
  }
  return csv_row(cells);
}

// rows handed in any order, from any thread, appended to a file in the
// order of their index as soon as every row before them is there
class OrderedRows {
 public:
  OrderedRows(const fs::path& file, Progress& progress)
      : out_(file, std::ios::binary | std::ios::app), progress_(progress) {
    if (!out_) throw Error("cannot append to " + file.string());
  }
  void add(std::size_t index, std::string row) {
    std::lock_guard<std::mutex> guard(mutex_);
    progress_.update(static_cast<double>(++received_));
    finished_.emplace(index, std::move(row));
    for (auto it = finished_.find(next_); it != finished_.end(); it = finished_.find(next_)) {
      out_ << it->second << '\n';
      out_.flush();
      finished_.erase(it);
      ++next_;
    }
  }

 private:
  std::ofstream out_;
  Progress& progress_;
  std::mutex mutex_;
  int received_ = 0;
  std::map<std::size_t, std::string> finished_;
  std::size_t next_ = 0;
};

}  // namespace

SweepOutcome run_sweep(SweepSpec spec, const SweepOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.trials) spec.trials = *o.trials;
  if (o.seed) spec.seed = *o.seed;
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count) {
    throw Error("sweep: shard " + std::to_string(o.shard_index) + "/" +
                std::to_string(o.shard_count) + " does not exist");
  }
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  const std::vector<std::string> header = trials_header(spec);
  const std::set<int> done = open_trials_file(spec, o, dir, header);
  std::vector<int> pending;
  for (int t = o.shard_index; t < spec.trials; t += o.shard_count) {
    if (!done.count(t)) pending.push_back(t);
  }

  // workers take trials in order; rows go out in that order as they finish
  Progress progress("ppfc-sim sweep " + spec.name, static_cast<double>(pending.size()), o.quiet);
  {
    OrderedRows rows(dir / kTrialsFile, progress);
    parallel_for(pending.size(), o.jobs,
                 [&](std::size_t i) { rows.add(i, trial_row(spec, pending[i], o, dir)); });
  }
  progress.finish();

  SweepOutcome outcome;
  outcome.trials_run = static_cast<int>(pending.size());
  outcome.trials_skipped = static_cast<int>(done.size());
  write_summary((dir / kTrialsFile).string(), (dir / kSummaryFile).string());
  write_sweep_report(dir, spec.name, spec.limits);
  const auto oc = std::find(header.begin(), header.end(), "outcome") - header.begin();
  for (const auto& row : read_trials(dir / kTrialsFile).rows)
    outcome.failures += row[oc] != "completed";
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace ppfc::app
