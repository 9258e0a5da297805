#include "tune/tune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "common/parallel.hpp"
#include "common/text.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/error.hpp"
#include "report/tune_report.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kSpecFile = "tune_spec.json";
constexpr double kRunErrorViolation = 10.0;  // a run that could not run at all

std::string join_cells(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
    cells.push_back(line.substr(start, comma - start));
  cells.push_back(line.substr(start));
  return cells;
}

// a metric of one run's metrics.json as a number (NaN when missing or null)
double metric_value(const json& metrics, const std::string& name) {
  const auto it = metrics.find(name);
  if (it == metrics.end() || !it->is_number()) return std::numeric_limits<double>::quiet_NaN();
  return it->get<double>();
}

// how far v is beyond a bound, relative to the bound (absolute when it is 0)
double excess(double v, double bound) { return (v - bound) / (bound != 0 ? std::abs(bound) : 1.0); }

// the limits one run breaks, as a violation (0: none)
double run_violation(const TuneSpec& spec, const json& run) {
  if (!run.contains("metrics")) return kRunErrorViolation;
  const json& m = run.at("metrics");
  double violation = 0;
  if (!spec.required_outcome.empty() && m.value("outcome", "") != spec.required_outcome) {
    // partly printed runs are less bad: a slope for the optimiser
    const double completion = metric_value(m, "path_completion");
    violation += 1.0 + (std::isfinite(completion) ? 1.0 - std::clamp(completion, 0.0, 1.0) : 1.0);
  }
  for (const MetricLimit& l : spec.limits) {
    const double v = metric_value(m, l.metric);
    if (!std::isfinite(v)) {
      violation += 1.0;
      continue;
    }
    if (l.has_max && v > l.max) violation += excess(v, l.max);
    if (l.has_min && v < l.min) violation += -excess(v, l.min);
  }
  return violation;
}

// one recorded metric over the runs: the objective's by the aggregate, a
// limit's by its worst run
double aggregated(const TuneSpec& spec, const json& runs, const std::string& name) {
  const bool in_objective = std::any_of(spec.objective.begin(), spec.objective.end(),
                                        [&](const ObjectiveTerm& t) { return t.metric == name; });
  bool worst_is_min = false;
  for (const MetricLimit& l : spec.limits) {
    if (l.metric == name) worst_is_min = l.has_min && !l.has_max;
  }
  double sum = 0, max = -std::numeric_limits<double>::infinity(),
         min = std::numeric_limits<double>::infinity();
  int count = 0;
  for (const json& run : runs) {
    if (!run.contains("metrics")) return std::numeric_limits<double>::quiet_NaN();
    const double v = metric_value(run.at("metrics"), name);
    if (!std::isfinite(v)) return std::numeric_limits<double>::quiet_NaN();
    sum += v;
    max = std::max(max, v);
    min = std::min(min, v);
    ++count;
  }
  if (count == 0) return std::numeric_limits<double>::quiet_NaN();
  if (in_objective) return spec.aggregate == Aggregate::mean ? sum / count : max;
  return worst_is_min ? min : max;
}

// ---- history.csv

struct History {
  HistoryCache cache;
  std::uintmax_t complete_bytes = 0;
};

// the complete rows of history.csv; a last line without its newline or with
// the wrong number of cells (a crash while writing) is left out
History read_history(const fs::path& file, const std::vector<std::string>& header,
                     std::size_t parameters) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  History h;
  std::size_t pos = 0;
  for (int line = 1; pos < text.size(); ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // half written
    const std::vector<std::string> cells = split_cells(text.substr(pos, end - pos));
    if (line == 1) {
      if (cells != header) {
        throw Error(file.string() + ":1: its columns differ from this tune's (" +
                    join_cells(header) + "); choose another --out");
      }
    } else {
      if (cells.size() != header.size()) break;
      std::vector<double> v(cells.size());
      bool whole = true;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        char* stop = nullptr;
        v[c] = std::strtod(cells[c].c_str(), &stop);
        whole = whole && !cells[c].empty() && *stop == '\0';
      }
      if (!whole) break;
      if (v[0] != static_cast<double>(h.cache.records.size())) {
        throw Error(file.string() + ":" + std::to_string(line) + ": expected evaluation " +
                    std::to_string(h.cache.records.size()) + ", found " + cells[0]);
      }
      HistoryRecord r;
      r.x.assign(v.begin() + 1, v.begin() + 1 + parameters);
      r.evaluation.objective = v[1 + parameters];
      r.evaluation.feasible = v[2 + parameters] != 0;
      r.evaluation.violation = v[3 + parameters];
      r.evaluation.recorded.assign(v.begin() + 4 + parameters, v.end());
      h.cache.records.push_back(r);
    }
    pos = end + 1;
    h.complete_bytes = pos;
  }
  return h;
}

std::string history_row(int index, const HistoryRecord& r) {
  std::vector<std::string> cells = {std::to_string(index)};
  for (double x : r.x) cells.push_back(full_precision(x));
  cells.push_back(full_precision(r.evaluation.objective));
  cells.push_back(r.evaluation.feasible ? "1" : "0");
  cells.push_back(full_precision(r.evaluation.violation));
  for (double m : r.evaluation.recorded) cells.push_back(full_precision(m));
  return join_cells(cells);
}

// what makes the history: everything but the evaluation budget
json spec_identity(const TuneSpec& spec) {
  json params = json::array(), objective = json::array(), limits = json::array(),
       scenarios = json::array(), set = json::array();
  for (const TuneParameter& p : spec.parameters)
    params.push_back({{"key", p.key}, {"min", p.min}, {"max", p.max}, {"log", p.log}});
  for (const ObjectiveTerm& t : spec.objective)
    objective.push_back({{"metric", t.metric}, {"weight", t.weight}, {"scale", t.scale}});
  for (const MetricLimit& l : spec.limits) {
    json j = {{"metric", l.metric}};
    if (l.has_min) j["min"] = l.min;
    if (l.has_max) j["max"] = l.max;
    limits.push_back(j);
  }
  for (const TuneSpec::Fixed& f : spec.set) set.push_back({{"key", f.key}, {"value", f.value}});
  for (const std::string& s : spec.scenarios) {
    // the scenario as resolved: an edit of the file breaks the replay too
    json seeds = json::array();
    for (std::uint64_t seed : spec.seeds) {
      const std::vector<double> starts = [&] {
        std::vector<double> v;
        for (const TuneParameter& p : spec.parameters) v.push_back(p.min);
        return v;
      }();
      seeds.push_back(scenario_hash(tune_scenario(spec, s, seed, starts)));
    }
    scenarios.push_back({{"file", s}, {"hashes", seeds}});
  }
  return {{"tune", spec.file},
          {"scenarios", scenarios},
          {"seeds", spec.seeds},
          {"set", set},
          {"parameters", params},
          {"objective", objective},
          {"limits", limits},
          {"outcome", spec.required_outcome},
          {"aggregate", spec.aggregate == Aggregate::mean ? "mean" : "max"},
          {"algorithm", algorithm_name(spec.algorithm)},
          {"initial_step", spec.initial_step},
          {"seed", spec.seed}};
}

// starts history.csv, or with --resume reads it (dropping a half-written last
// row) after checking that the folder holds this very tune
HistoryCache open_history(const TuneSpec& spec, const Bounds& bounds, const TuneRunOptions& o,
                          const fs::path& dir, const json& identity) {
  const fs::path file = dir / kHistoryFile, spec_file = dir / kSpecFile;
  const std::vector<std::string> header = history_header(spec);
  HistoryCache cache;
  if (fs::exists(file) && fs::file_size(file) > 0) {
    if (!o.resume) {
      throw Error(dir.string() + " already holds a tune (" + file.string() +
                  "); --resume continues it, or choose another --out");
    }
    if (fs::exists(spec_file)) {
      std::ifstream in(spec_file);
      const json before = json::parse(in, nullptr, false);
      if (before != identity) {
        throw Error(dir.string() + " holds another tune (" + spec_file.string() + " differs from " +
                    spec.file + " as it is now); choose another --out");
      }
    }
    History h = read_history(file, header, bounds.size());
    fs::resize_file(file, h.complete_bytes);
    cache = std::move(h.cache);
  } else {
    write_file_atomically(file.string(), join_cells(header) + "\n");
  }
  write_file_atomically(spec_file.string(), identity.dump(2) + "\n");
  return cache;
}

std::string tuned_yaml(const TuneSpec& spec, const HistoryRecord& best, int index, int budget) {
  char head[256];
  std::snprintf(head, sizeof head, "# ppfc-sim tune %s: evaluation %d of %d, objective %.6g (%s)\n",
                spec.file_as_given.c_str(), index, budget, best.evaluation.objective,
                best.evaluation.feasible ? "feasible" : "infeasible");
  return head + overlay_yaml(spec, best.x);
}

json best_json(const TuneSpec& spec, const HistoryRecord& r, int index, const json& runs) {
  json params = json::object(), metrics = json::object();
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) params[spec.parameters[i].key] = r.x[i];
  const std::vector<std::string> names = recorded_metrics(spec);
  for (std::size_t i = 0; i < names.size() && i < r.evaluation.recorded.size(); ++i) {
    const double v = r.evaluation.recorded[i];
    metrics[names[i]] = std::isfinite(v) ? json(v) : json(nullptr);
  }
  return {{"evaluation", index},
          {"objective", r.evaluation.objective},
          {"feasible", r.evaluation.feasible},
          {"violation", r.evaluation.violation},
          {"parameters", params},
          {"metrics", metrics},
          {"runs", runs}};
}

// the runs of the best point from an earlier tune.json, when it is that point
json earlier_runs(const fs::path& file, int index) {
  if (!fs::exists(file)) return nullptr;
  std::ifstream in(file);
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("best") || !j["best"].is_object()) return nullptr;
  const json& b = j["best"];
  if (b.value("evaluation", -1) != index || !b.contains("runs")) return nullptr;
  return b["runs"];
}

}  // namespace

std::vector<std::string> history_header(const TuneSpec& spec) {
  std::vector<std::string> header = {"evaluation"};
  for (const TuneParameter& p : spec.parameters) header.push_back(p.key);
  for (const char* c : {"objective", "feasible", "violation"}) header.push_back(c);
  for (const std::string& m : recorded_metrics(spec)) header.push_back(m);
  return header;
}

Evaluation score_runs(const TuneSpec& spec, const json& runs) {
  Evaluation e;
  int not_completed = 0;
  for (const json& run : runs) {
    e.violation += run_violation(spec, run);
    if (!run.contains("metrics") || run["metrics"].value("outcome", "") != "completed")
      ++not_completed;
  }
  for (const std::string& name : recorded_metrics(spec)) {
    e.recorded.push_back(name == "runs_not_completed" ? not_completed
                                                      : aggregated(spec, runs, name));
  }
  double objective = 0;
  for (std::size_t i = 0; i < spec.objective.size(); ++i) {
    objective += spec.objective[i].weight * e.recorded[i] / spec.objective[i].scale;
  }
  if (!std::isfinite(objective)) e.violation += 1.0;  // a metric without a value
  e.feasible = e.violation == 0 && !runs.empty();
  e.objective = e.feasible ? objective : infeasible_objective(e.violation);
  return e;
}

PointResult evaluate_point(const TuneSpec& spec, const std::vector<double>& values, int jobs) {
  struct Job {
    std::string scenario;
    std::uint64_t seed;
  };
  std::vector<Job> list;
  for (const std::string& s : spec.scenarios) {
    for (std::uint64_t seed : spec.seeds) list.push_back({s, seed});
  }
  std::vector<json> runs(list.size());
  parallel_for(list.size(), jobs, [&](std::size_t i) {
    json run = {{"scenario", list[i].scenario}, {"seed", list[i].seed}};
    try {
      const Scenario s = tune_scenario(spec, list[i].scenario, list[i].seed, values);
      RunOptions options;
      options.quiet = true;
      run["metrics"] = to_json(run_world(build_world(s), options).metrics);
    } catch (const std::exception& e) {
      run["error"] = e.what();
    }
    runs[i] = std::move(run);
  });
  PointResult p;
  p.runs = json(runs);
  p.evaluation = score_runs(spec, p.runs);
  return p;
}

TuneOutcome tune_folder(const TuneSpec& spec, const Bounds& bounds, const PointEvaluator& evaluate,
                        const TuneRunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  const HistoryCache cache = open_history(spec, bounds, o, dir, spec_identity(spec));
  const int budget = o.max_evaluations.value_or(spec.max_evaluations);

  std::ofstream out(dir / kHistoryFile, std::ios::binary | std::ios::app);
  if (!out) throw Error("cannot append to " + (dir / kHistoryFile).string());
  std::vector<HistoryRecord> seen;
  json last_runs, best_runs;
  int best = -1, fresh = 0;
  double fresh_seconds = 0;
  const auto write_results = [&](int evaluations) {
    const HistoryRecord& b = seen.at(best);
    if (b.evaluation.feasible) {
      write_file_atomically((dir / kTunedFile).string(), tuned_yaml(spec, b, best, budget));
    }
    json j = {{"tune", spec.file},
              {"name", spec.name},
              {"algorithm", algorithm_name(spec.algorithm)},
              {"evaluations", evaluations},
              {"max_evaluations", budget},
              {"replayed", static_cast<int>(std::min(cache.records.size(), seen.size()))},
              {"wall_time_s", seconds()},
              {"wall_time_per_evaluation_s", fresh > 0 ? fresh_seconds / fresh : 0.0},
              {"best_objective", b.evaluation.objective},
              {"best", best_json(spec, b, best, best_runs)}};
    write_file_atomically((dir / kTuneJsonFile).string(), j.dump(2) + "\n");
  };

  TuneOptions options;
  options.algorithm = spec.algorithm;
  options.max_evaluations = budget;
  options.seed = spec.seed;
  options.initial_step = spec.initial_step;
  for (const TuneParameter& p : spec.parameters) options.names.push_back(p.key);
  options.on_evaluation = [&](int index, const HistoryRecord& r, bool replayed) {
    seen.push_back(r);
    if (!replayed) {
      out << history_row(index, r) << '\n';
      out.flush();
      if (!out) throw Error("cannot append to " + (dir / kHistoryFile).string());
    }
    const int b = best_record(seen);
    const bool improved = b != best;
    best = b;
    if (improved) best_runs = replayed ? earlier_runs(dir / kTuneJsonFile, b) : last_runs;
    if (!o.quiet && !replayed) {
      std::fprintf(stderr,
                   "tune %s: evaluation %d/%d: objective %.6g (%s), best %.6g (evaluation %d), "
                   "%.1f s\n",
                   spec.name.c_str(), index + 1, budget, r.evaluation.objective,
                   r.evaluation.feasible ? "feasible" : "infeasible", seen[b].evaluation.objective,
                   b, seconds());
    }
    if (improved && !replayed) write_results(index + 1);
  };
  const auto f = [&](const std::vector<double>& x) {
    const auto t0 = std::chrono::steady_clock::now();
    PointResult p = evaluate(x);
    fresh_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++fresh;
    last_runs = std::move(p.runs);
    return p.evaluation;
  };
  if (!o.quiet && !cache.records.empty()) {
    std::fprintf(stderr, "tune %s: replaying %zu evaluations of %s\n", spec.name.c_str(),
                 cache.records.size(), (dir / kHistoryFile).string().c_str());
  }
  TuneResult result;
  try {
    result = minimize(f, bounds, options, &cache);
  } catch (const Error& e) {
    if (std::string(e.what()).rfind("replaying", 0) != 0) throw;
    throw Error((dir / kHistoryFile).string() + ": " + e.what());
  }

  TuneOutcome outcome;
  outcome.evaluations = static_cast<int>(result.history.size());
  outcome.replayed = result.replayed;
  outcome.stop = result.stop;
  if (result.best >= 0) {
    // the best point's runs when it came from an earlier call that left none
    if (best_runs.is_null()) best_runs = evaluate(result.history[result.best].x).runs;
    write_results(outcome.evaluations);
    outcome.best = result.best;
    outcome.best_objective = result.history[result.best].evaluation.objective;
    outcome.best_feasible = result.history[result.best].evaluation.feasible;
  }
  write_tune_report(dir, spec.name);
  outcome.wall_time_s = seconds();
  outcome.wall_time_per_evaluation_s = fresh > 0 ? fresh_seconds / fresh : 0.0;
  return outcome;
}

TuneOutcome run_tune(const TuneSpec& spec, const TuneRunOptions& options) {
  const int jobs = options.jobs;
  return tune_folder(
      spec, tune_bounds(spec),
      [&spec, jobs](const std::vector<double>& x) { return evaluate_point(spec, x, jobs); },
      options);
}

}  // namespace ppfc::app
