#include "tune/score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ppfc::app {

namespace {

using nlohmann::json;

constexpr double kRunErrorViolation = 10.0;  // a run that could not run at all

// how far v is beyond a bound, relative to the bound (absolute when it is 0)
double excess(double v, double bound) { return (v - bound) / (bound != 0 ? std::abs(bound) : 1.0); }

// the limits one run breaks, as a violation (0: none)
double run_violation(const TuneSpec& spec, const TuneRun& run) {
  if (!run.metrics) return kRunErrorViolation;
  const RunMetrics& m = *run.metrics;
  double violation = 0;
  if (spec.required_outcome && m.outcome != *spec.required_outcome) {
    // partly printed runs are less bad: a slope for the optimiser
    const double completion = m.path_completion;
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
double aggregated(const TuneSpec& spec, const std::vector<TuneRun>& runs, MetricId id) {
  const bool in_objective = std::any_of(spec.objective.begin(), spec.objective.end(),
                                        [&](const ObjectiveTerm& t) { return t.metric == id; });
  bool worst_is_min = false;
  for (const MetricLimit& l : spec.limits) {
    if (l.metric == id) worst_is_min = l.has_min && !l.has_max;
  }
  double sum = 0, max = -std::numeric_limits<double>::infinity(),
         min = std::numeric_limits<double>::infinity();
  int count = 0;
  for (const TuneRun& run : runs) {
    if (!run.metrics) return std::numeric_limits<double>::quiet_NaN();
    const double v = metric_value(*run.metrics, id);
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

}  // namespace

Evaluation score_runs(const TuneSpec& spec, const std::vector<TuneRun>& runs) {
  Evaluation e;
  int not_completed = 0;
  for (const TuneRun& run : runs) {
    e.violation += run_violation(spec, run);
    if (!run.metrics || run.metrics->outcome != Outcome::completed) ++not_completed;
  }
  for (const MetricId id : recorded_metric_ids(spec))
    e.recorded.push_back(aggregated(spec, runs, id));
  e.recorded.push_back(not_completed);  // runs_not_completed
  double objective = 0;
  for (std::size_t i = 0; i < spec.objective.size(); ++i) {
    objective += spec.objective[i].weight * e.recorded[i] / spec.objective[i].scale;
  }
  if (!std::isfinite(objective)) e.violation += 1.0;  // a metric without a value
  e.feasible = e.violation == 0 && !runs.empty();
  e.objective = e.feasible ? objective : infeasible_objective(e.violation);
  return e;
}

json runs_json(const std::vector<TuneRun>& runs) {
  json out = json::array();
  for (const TuneRun& r : runs) {
    json j = {{"scenario", r.scenario}, {"seed", r.seed}};
    if (r.metrics) {
      j["metrics"] = to_json(*r.metrics);
    } else {
      j["error"] = r.error;
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace ppfc::app
