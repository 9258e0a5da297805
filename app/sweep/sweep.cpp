#include "sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"
#include "common/atomic_write.hpp"
#include "common/parallel.hpp"
#include "common/folder_lock.hpp"
#include "common/progress.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kTrials = "trials.csv";
const char* const kSummary = "summary.json";

// ---------------------------------------------------------------- CSV

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_cell(cells[i]);
  }
  return out;
}

// one line of cells; false when the line ends inside quotes
bool parse_csv_line(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return !quoted;
}

struct TrialsFile {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::uintmax_t complete_bytes = 0;  // up to the end of the last complete row
};

// the complete rows of a trials.csv; a last line without its newline or with
// the wrong number of cells (a crash while writing) is left out
TrialsFile read_trials(const fs::path& file) {
  TrialsFile t;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // no newline: half written
    const std::string line = text.substr(pos, end - pos);
    ++line_number;
    std::vector<std::string> cells;
    const bool whole = parse_csv_line(line, cells);
    if (line_number == 1) {
      if (!whole || cells.size() < 2 || cells[0] != "trial" || cells[1] != "seed") {
        throw Error(file.string() + ":1: expected a trials.csv header 'trial,seed,...'");
      }
      t.header = cells;
    } else {
      if (!whole || cells.size() != t.header.size()) break;
      t.rows.push_back(cells);
    }
    pos = end + 1;
    t.complete_bytes = pos;
  }
  return t;
}


// ---------------------------------------------------------------- metrics

std::vector<std::string> metric_cells(const RunMetrics& m) {
  const json j = to_json(m);
  std::vector<std::string> cells;
  for (const std::string& column : metric_columns()) {
    const json& v = j.at(column);
    if (v.is_string()) {
      cells.push_back(v.get<std::string>());
    } else if (v.is_number_float()) {
      std::ostringstream s;
      s.precision(17);
      s << v.get<double>();
      cells.push_back(s.str());
    } else {
      cells.push_back(v.dump());
    }
  }
  return cells;
}

double percentile(std::vector<double> sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double pos = p * (sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

// JSON has no NaN: write null
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

std::vector<std::string> metric_columns() {
  std::vector<std::string> out;
  const json metrics = to_json(RunMetrics{});
  for (const auto& [key, value] : metrics.items()) {
    if (key == "seed" || key == "scenario") continue;  // trials.csv has them already
    out.push_back(key);
  }
  return out;
}

bool is_timing_column(const std::string& c) {
  return c == "wall_time_s" || c == "realtime_factor" || c.rfind("solve_time_", 0) == 0 ||
         c == "solve_overruns";
}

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

void write_summary(const std::string& trials_csv, const std::string& summary_json) {
  const TrialsFile t = read_trials(trials_csv);
  const auto column_index = [&](const std::string& name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    return it == t.header.end() ? -1 : static_cast<int>(it - t.header.begin());
  };
  const int outcome = column_index("outcome");
  int failures = 0;
  for (const auto& row : t.rows) failures += outcome >= 0 && row[outcome] != "completed";
  json metrics = json::object();
  for (const std::string& column : metric_columns()) {
    const int c = column_index(column);
    if (c < 0 || column == "outcome" || column == "scenario_hash") continue;
    std::vector<double> v;
    for (const auto& row : t.rows) {
      char* end = nullptr;
      const double x = std::strtod(row[c].c_str(), &end);
      if (!row[c].empty() && end && *end == '\0' && std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean = v.empty() ? std::nan("") : mean / v.size();
    for (double x : v) var += (x - mean) * (x - mean);
    metrics[column] = {{"count", v.size()},
                       {"mean", number_or_null(mean)},
                       {"std", number_or_null(v.empty() ? std::nan("") : std::sqrt(var / v.size()))},
                       {"p5", number_or_null(percentile(v, 0.05))},
                       {"p50", number_or_null(percentile(v, 0.5))},
                       {"p95", number_or_null(percentile(v, 0.95))},
                       {"max", number_or_null(v.empty() ? std::nan("") : v.back())}};
  }
  const json summary = {{"trials", t.rows.size()},
                        {"failures", failures},
                        {"completed", static_cast<int>(t.rows.size()) - failures},
                        {"metrics", metrics}};
  write_file_atomically(summary_json, summary.dump(2) + "\n");
}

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

  std::vector<std::string> header = {"trial", "seed"};
  for (const std::string& c : parameter_columns(spec)) header.push_back(c);
  for (const std::string& c : metric_columns()) header.push_back(c);

  // what is already there
  const fs::path trials_file = dir / kTrials;
  std::set<int> done;
  const json identity = {{"sweep", spec.file},   {"base", spec.base},
                         {"seed", spec.seed},    {"trials", spec.trials},
                         {"shard", std::to_string(o.shard_index) + "/" +
                                       std::to_string(o.shard_count)}};
  const fs::path identity_file = dir / "sweep.json";
  if (fs::exists(trials_file) && fs::file_size(trials_file) > 0) {
    if (!o.resume) {
      throw Error(dir.string() + " already holds a sweep (" + trials_file.string() +
                  "); --resume continues it, or choose another --out");
    }
    if (fs::exists(identity_file)) {
      std::ifstream in(identity_file);
      const json before = json::parse(in, nullptr, false);
      if (before != identity) {
        throw Error(dir.string() + " holds another sweep (" + identity_file.string() +
                    " differs: " + before.dump() + "); choose another --out");
      }
    }
    const TrialsFile existing = read_trials(trials_file);
    if (existing.header != header) {
      throw Error(trials_file.string() + ": its columns differ from this sweep's");
    }
    for (const auto& row : existing.rows) done.insert(std::stoi(row[0]));
    // drop a half-written last row
    fs::resize_file(trials_file, existing.complete_bytes);
  } else {
    write_file_atomically(trials_file.string(), csv_row(header) + "\n");
  }
  write_file_atomically(identity_file.string(), identity.dump(2) + "\n");

  std::vector<int> pending;
  for (int t = o.shard_index; t < spec.trials; t += o.shard_count) {
    if (!done.count(t)) pending.push_back(t);
  }
  SweepOutcome outcome;
  outcome.trials_skipped = static_cast<int>(done.size());

  std::ofstream out(trials_file, std::ios::binary | std::ios::app);
  if (!out) throw Error("cannot append to " + trials_file.string());

  // workers take trials in order; rows go out in that order as soon as the
  // ones before them are done
  std::mutex mutex;
  std::map<std::size_t, std::string> finished;  // pending index -> row
  std::size_t next_to_write = 0;
  Progress progress("ppfc-sim sweep " + spec.name, static_cast<double>(pending.size()), o.quiet);
  int completed_count = 0;

  const auto run_trial = [&](int trial) {
    const TrialDraw draw = draw_trial(spec, trial);
    std::vector<std::string> cells = {std::to_string(trial), ""};
    cells.insert(cells.end(), draw.cells.begin(), draw.cells.end());
    try {
      const Scenario s = trial_scenario(spec, draw);
      cells[1] = std::to_string(s.seed);
      const World world = build_world(s);
      RunOptions options;
      options.quiet = true;
      if (o.keep_runs) {
        char name[32];
        std::snprintf(name, sizeof name, "trial_%06d", trial);
        options.out_dir = (dir / "runs" / name).string();
      }
      const RunResult r = run_world(world, options);
      const std::vector<std::string> m = metric_cells(r.metrics);
      cells.insert(cells.end(), m.begin(), m.end());
    } catch (const std::exception& e) {
      // the trial could not run: its row says why, its metrics stay empty
      RunMetrics empty;
      empty.outcome = std::string("error: ") + e.what();
      for (const std::string& column : metric_columns()) {
        cells.push_back(column == "outcome" ? empty.outcome : "");
      }
    }
    return csv_row(cells);
  };

  parallel_for(pending.size(), o.jobs, [&](std::size_t i) {
    std::string row = run_trial(pending[i]);
    std::lock_guard<std::mutex> guard(mutex);
    finished.emplace(i, std::move(row));
    while (finished.count(next_to_write)) {
      out << finished[next_to_write] << '\n';
      out.flush();
      finished.erase(next_to_write);
      ++next_to_write;
    }
    progress.update(++completed_count);
  });
  progress.finish();
  out.close();
  outcome.trials_run = static_cast<int>(pending.size());

  write_summary(trials_file.string(), (dir / kSummary).string());
  const TrialsFile all = read_trials(trials_file);
  const auto oc = std::find(header.begin(), header.end(), "outcome") - header.begin();
  for (const auto& row : all.rows) outcome.failures += row[oc] != "completed";
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

void merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw Error("merge: no shard folders given");
  std::vector<std::string> header;
  std::map<int, std::vector<std::string>> rows;
  for (const std::string& d : dirs) {
    const fs::path file = fs::path(d) / kTrials;
    if (!fs::exists(file)) throw Error("merge: " + file.string() + " does not exist");
    const TrialsFile t = read_trials(file);
    if (header.empty()) header = t.header;
    if (t.header != header) throw Error("merge: " + file.string() + " has other columns");
    for (const auto& row : t.rows) {
      const int trial = std::stoi(row[0]);
      const auto [it, inserted] = rows.emplace(trial, row);
      if (inserted) continue;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (!is_timing_column(header[c]) && it->second[c] != row[c]) {
          throw Error("merge: trial " + std::to_string(trial) + " differs in '" + header[c] +
                      "' between shards (" + it->second[c] + " and " + row[c] + ")");
        }
      }
    }
  }
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  std::string text = csv_row(header) + "\n";
  for (const auto& [trial, row] : rows) text += csv_row(row) + "\n";
  write_file_atomically((dir / kTrials).string(), text);
  write_summary((dir / kTrials).string(), (dir / kSummary).string());
}

}  // namespace ppfc::app
