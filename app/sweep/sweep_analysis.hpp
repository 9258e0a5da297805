#pragma once

// What a sweep's trials say about its question, typed: which swept
// parameter moves which metric, and how far each parameter may go before a
// limit fails. summary.json holds it ("analysis"), summary.md and sweep.png
// show it (sweep/sweep_report.hpp).
//
// The parameters are read from the trials' label columns: a ball's three
// columns (key[0], key[1], key[2]) make its magnitude, the axis it is
// shown and judged on, and its components, ranked beside it (an effect even
// in a component, which no rank correlation sees, shows in its first-order
// index); a scalar's column its value. A drawn `seed` and a column that is
// no number (a choice of texts) are left out.
//
// For each metric shown (sweep_metrics) that varies over the completed
// trials and each parameter: Spearman's rho and the first-order index
// (sweep/sweep_stats.hpp; the index where the trials allow, 40 or more;
// the parameters being drawn independently, a ball's components aside).
// For each limit and each magnitude or scalar: its reach
// (sweep/limit_reach.hpp), every trial counted, one that did not complete
// beyond the limit.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/metric_limits.hpp"
#include "study/study_row.hpp"
#include "sweep/limit_reach.hpp"

namespace ppfc::app {

// a swept parameter as the report reads it, one value per trial row
struct SweepAxis {
  std::string key;    // the scenario key ("calibration.translation_mm")
  std::string name;   // "calibration.translation_mm |.|", "calibration.translation_mm[1]"
  std::string words;  // "registration translation error, magnitude" (the schema's description)
  std::string label;  // words and unit: "registration translation error, magnitude (mm)"
  std::string unit;
  int component = -1;          // a ball's component (0, 1, 2); -1: a magnitude or a scalar
  bool ball = false;           // a ball's magnitude or component
  std::vector<double> values;  // per row; NaN where the cell is no number
};

struct MetricInfluence {
  MetricId metric{};
  std::size_t axis = 0;    // into SweepAnalysis::axes
  int trials = 0;          // completed trials with a value
  double spearman = 0;     // NaN: too few trials, or a constant
  double first_order = 0;  // NaN: the trials do not allow it
  int bins = 0;
};

struct LimitReachOf {
  MetricLimit limit;
  std::size_t axis = 0;
  LimitReach reach;
};

struct SweepAnalysis {
  std::vector<SweepAxis> axes;
  std::vector<MetricId> metrics;           // shown, varying over the completed trials
  std::vector<MetricId> constant;          // shown, one value in every completed trial
  std::vector<MetricInfluence> influence;  // metrics x axes, in their orders
  std::vector<LimitReachOf> reach;         // limits x the magnitudes and scalars
};

// the metrics a sweep shows: the limits' in their order, then the error
// metrics of interest
std::vector<MetricId> sweep_metrics(const std::vector<MetricLimit>& limits);

// the parameters of the trials' label columns (after "trial" and "seed")
std::vector<SweepAxis> sweep_axes(const StudyRows& trials);

// per row: the metric's value of a completed trial, NaN otherwise
std::vector<double> completed_values(const StudyRows& trials, MetricId id);

SweepAnalysis analyse_sweep(const StudyRows& trials, const std::vector<MetricLimit>& limits);

// summary.json's "analysis": parameters, influence, reach (NaN as null)
nlohmann::json analysis_json(const SweepAnalysis& analysis);

// the limit on metric, nullptr when there is none
const MetricLimit* limit_of(const std::vector<MetricLimit>& limits, MetricId metric);

// "max 0.3", "min 0.95", "min 0.1, max 0.3"
std::string limit_text(const MetricLimit& limit);

// a reach in words: "up to", "throughout", "not at all"
const char* held_text(LimitReach::Held held);

}  // namespace ppfc::app
