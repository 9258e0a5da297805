#include "tune/tune.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/atomic_write.hpp"
#include "common/folder_lock.hpp"
#include "common/text.hpp"
#include "ppfc/error.hpp"
#include "study/jobs.hpp"
#include "tune/history.hpp"
#include "tune/tune_report.hpp"

namespace ppfc::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

// a tune's folder while the optimiser runs: history.csv appended as each
// evaluation finishes, tuned.yaml and tune.json rewritten when the best
// improves, the progress line
class TuneFolder {
 public:
  TuneFolder(const TuneSpec& spec, const TuneRunOptions& o, const fs::path& dir,
             const HistoryCache& cache, int budget)
      : spec_(spec),
        o_(o),
        dir_(dir),
        cache_(cache),
        budget_(budget),
        out_(dir / kHistoryFile, std::ios::binary | std::ios::app) {
    if (!out_) throw Error("cannot append to " + (dir / kHistoryFile).string());
  }

  // the objective of a point not in the history: the evaluator's, timed
  Evaluation evaluate(const PointEvaluator& evaluator, const std::vector<double>& x) {
    const auto t0 = std::chrono::steady_clock::now();
    PointResult p = evaluator(x);
    fresh_seconds_ += seconds_since(t0);
    ++fresh_;
    last_runs_ = runs_json(p.runs);
    return p.evaluation;
  }

  // every evaluation, replayed or fresh, in order
  void add(int index, const HistoryRecord& r, bool replayed) {
    seen_.push_back(r);
    if (!replayed) {
      out_ << history_row(index, r) << '\n';
      out_.flush();
      if (!out_) throw Error("cannot append to " + (dir_ / kHistoryFile).string());
    }
    const int b = best_record(seen_);
    const bool improved = b != best_;
    best_ = b;
    if (improved) best_runs_ = replayed ? earlier_runs(dir_ / kTuneJsonFile, b) : last_runs_;
    if (!o_.quiet && !replayed) print_progress(index, r);
    if (improved && !replayed) write_results(index + 1);
  }

  // the best point's runs when it came from an earlier call that left none
  void complete_best_runs(const PointEvaluator& evaluator, const std::vector<double>& x) {
    if (best_runs_.is_null()) best_runs_ = runs_json(evaluator(x).runs);
  }

  void write_results(int evaluations) const {
    const HistoryRecord& b = seen_.at(best_);
    if (b.evaluation.feasible) {
      write_file_atomically((dir_ / kTunedFile).string(), tuned_yaml(spec_, b, best_, budget_));
    }
    const json j = {{"tune", spec_.file},
                    {"name", spec_.name},
                    {"algorithm", algorithm_name(spec_.algorithm)},
                    {"evaluations", evaluations},
                    {"max_evaluations", budget_},
                    {"replayed", static_cast<int>(std::min(cache_.records.size(), seen_.size()))},
                    {"wall_time_s", seconds_since(start_)},
                    {"wall_time_per_evaluation_s", per_evaluation_s()},
                    {"best_objective", b.evaluation.objective},
                    {"best", best_json(spec_, b, best_, best_runs_)}};
    write_file_atomically((dir_ / kTuneJsonFile).string(), j.dump(2) + "\n");
  }

  double per_evaluation_s() const { return fresh_ > 0 ? fresh_seconds_ / fresh_ : 0.0; }
  double wall_time_s() const { return seconds_since(start_); }

  // every evaluation so far, replayed or fresh, as the report reads them
  TuneHistory history() const {
    TuneHistory h{{}, recorded_metrics(spec_), seen_};
    for (const TuneParameter& p : spec_.parameters) h.parameters.push_back(p.key);
    return h;
  }

 private:
  void print_progress(int index, const HistoryRecord& r) const {
    std::fprintf(stderr,
                 "tune %s: evaluation %d/%d: objective %.6g (%s), best %.6g (evaluation %d), "
                 "%.1f s\n",
                 spec_.name.c_str(), index + 1, budget_, r.evaluation.objective,
                 r.evaluation.feasible ? "feasible" : "infeasible",
                 seen_[best_].evaluation.objective, best_, wall_time_s());
  }

  const TuneSpec& spec_;
  const TuneRunOptions& o_;
  const fs::path dir_;
  const HistoryCache& cache_;
  const int budget_;
  std::ofstream out_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::vector<HistoryRecord> seen_;
  json last_runs_, best_runs_;
  int best_ = -1, fresh_ = 0;
  double fresh_seconds_ = 0;
};

TuneOptions optimizer_options(const TuneSpec& spec, int budget) {
  TuneOptions options;
  options.algorithm = spec.algorithm;
  options.max_evaluations = budget;
  options.seed = spec.seed;
  options.initial_step = spec.initial_step;
  for (const TuneParameter& p : spec.parameters) options.names.push_back(p.key);
  return options;
}

}  // namespace

PointResult evaluate_point(const TuneSpec& spec, const std::vector<double>& values, int jobs) {
  // every (scenario, seed) run as a job of the study engine; a scenario the
  // values do not make (a check between keys) is a run that could not run
  std::vector<Job> list;
  PointResult p;
  for (const std::string& file : spec.scenarios) {
    for (std::uint64_t seed : spec.seeds) {
      Job job;
      try {
        job.scenario = tune_scenario(spec, file, seed, values);
      } catch (const std::exception& e) {
        job.error = e.what();
      }
      list.push_back(std::move(job));
      p.runs.push_back({file, seed, std::nullopt, ""});
    }
  }
  const std::vector<JobResult> results = run_all_jobs(list, jobs);
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    p.runs[i].metrics = results[i].metrics;
    p.runs[i].error = results[i].error;
  }
  p.evaluation = score_runs(spec, p.runs);
  return p;
}

TuneOutcome tune_folder(const TuneSpec& spec, const Bounds& bounds, const PointEvaluator& evaluate,
                        const TuneRunOptions& o) {
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  FolderLock lock(dir.string());
  const HistoryCache cache = open_history(spec, dir, o.resume, o.restart);
  const int budget = o.max_evaluations.value_or(spec.max_evaluations);
  TuneFolder folder(spec, o, dir, cache, budget);

  TuneOptions options = optimizer_options(spec, budget);
  options.on_evaluation = [&](int index, const HistoryRecord& r, bool replayed) {
    folder.add(index, r, replayed);
  };
  if (!o.quiet && !cache.records.empty()) {
    std::fprintf(stderr, "tune %s: replaying %zu evaluations of %s\n", spec.name.c_str(),
                 cache.records.size(), (dir / kHistoryFile).string().c_str());
  }
  TuneResult result;
  try {
    result = minimize([&](const std::vector<double>& x) { return folder.evaluate(evaluate, x); },
                      bounds, options, &cache);
  } catch (const ReplayError& e) {
    throw Error((dir / kHistoryFile).string() + ": " + e.what());
  }

  // the end of the study
  TuneOutcome outcome;
  outcome.evaluations = static_cast<int>(result.history.size());
  outcome.replayed = result.replayed;
  outcome.stop = result.stop;
  if (result.best >= 0) {
    folder.complete_best_runs(evaluate, result.history[result.best].x);
    folder.write_results(outcome.evaluations);
    outcome.best = result.best;
    outcome.best_objective = result.history[result.best].evaluation.objective;
    outcome.best_feasible = result.history[result.best].evaluation.feasible;
  }
  outcome.summary = write_tune_report(dir, spec.name, folder.history());
  outcome.wall_time_s = folder.wall_time_s();
  outcome.wall_time_per_evaluation_s = folder.per_evaluation_s();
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
