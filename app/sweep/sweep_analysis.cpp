#include "sweep/sweep_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

#include "metrics/metric_facts.hpp"
#include "report/table.hpp"
#include "scenario/schema.hpp"
#include "sweep/sweep_stats.hpp"

namespace ppfc::app {

namespace {

using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the error metrics a sweep shows after its limits'
const std::vector<MetricId>& metrics_of_interest() {
  using M = MetricId;
  static const std::vector<MetricId> m = {M::position_rms_mm,
                                          M::position_floor_rms_mm,
                                          M::tracking_rms_mm,
                                          M::angle_rms_deg,
                                          M::layer_height_rms_error_mm,
                                          M::layer_height_max_error_mm,
                                          M::speed_along_path_max_mm_s,
                                          M::backtrack_mm,
                                          M::path_coverage,
                                          M::bead_placement_rms_mm,
                                          M::bead_on_target,
                                          M::true_gap_rms_error_mm};
  return m;
}

double number_of(const std::string& cell) {
  if (cell.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() ? v : kNaN;
}

// "key" of a column "key[i]", and i; -1 for a scalar's column
std::pair<std::string, int> split_column(const std::string& column) {
  const std::size_t n = column.size();
  if (n > 3 && column[n - 3] == '[' && column[n - 1] == ']' && column[n - 2] >= '0' &&
      column[n - 2] <= '2') {
    return {column.substr(0, n - 3), column[n - 2] - '0'};
  }
  return {column, -1};
}

// the key's description and unit in the schema: "registration rotation error" (its
// parenthesis left out) and "deg"; the key itself when the schema lacks it
std::pair<std::string, std::string> key_words(const std::string& key) {
  const detail::Key* k = detail::find_key(key);
  if (!k || k->doc.empty()) return {key, k ? k->unit : ""};
  return {k->doc.substr(0, k->doc.find(" (")), k->unit};
}

std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " (" + unit + ")";
}

// a ball's magnitude axis and its components, from the columns key[0..2]
void add_ball(const StudyRows& trials, const std::string& key, const std::size_t first[3],
              std::vector<SweepAxis>& out) {
  const auto [words, unit] = key_words(key);
  const std::string length = words + ", magnitude";
  SweepAxis magnitude{key, key + " |.|", length, with_unit(length, unit), unit, -1, true, {}};
  std::vector<SweepAxis> parts;
  for (int i = 0; i < 3; ++i) {
    const std::string axis(1, "xyz"[i]);
    const std::string part = words + ", " + axis + " component";
    parts.push_back(
        {key, key + "[" + std::to_string(i) + "]", part, with_unit(part, unit), unit, i, true, {}});
  }
  for (const StudyRow& row : trials.rows) {
    double squares = 0;
    for (int i = 0; i < 3; ++i) {
      const double v = first[i] < row.labels.size() ? number_of(row.labels[first[i]]) : kNaN;
      parts[i].values.push_back(v);
      squares += v * v;
    }
    magnitude.values.push_back(std::sqrt(squares));
  }
  out.push_back(std::move(magnitude));
  for (SweepAxis& p : parts) out.push_back(std::move(p));
}

void add_scalar(const StudyRows& trials, const std::string& key, std::size_t column,
                std::vector<SweepAxis>& out) {
  const auto [words, unit] = key_words(key);
  SweepAxis a{key, key, words, with_unit(words, unit), unit, -1, false, {}};
  bool numbers = false;
  for (const StudyRow& row : trials.rows) {
    a.values.push_back(column < row.labels.size() ? number_of(row.labels[column]) : kNaN);
    numbers = numbers || std::isfinite(a.values.back());
  }
  if (numbers) out.push_back(std::move(a));
}

// the pairs of a metric and an axis where both have a value
void pairs_of(const std::vector<double>& x, const std::vector<double>& y, std::vector<double>& xs,
              std::vector<double>& ys) {
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    xs.push_back(x[i]);
    ys.push_back(y[i]);
  }
}

// the finite values differ by more than rounding (a coverage of 1 - 2e-14 and 1 + 3e-14 is one)
bool spread_beyond_rounding(const std::vector<double>& y) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : y) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return hi - lo > 1e-9 * std::max(1.0, std::abs(hi));
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

std::vector<MetricId> sweep_metrics(const std::vector<MetricLimit>& limits) {
  std::vector<MetricId> out;
  for (const MetricLimit& l : limits) {
    if (std::find(out.begin(), out.end(), l.metric) == out.end()) out.push_back(l.metric);
  }
  for (const MetricId m : metrics_of_interest()) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

std::vector<SweepAxis> sweep_axes(const StudyRows& trials) {
  std::vector<SweepAxis> out;
  const std::vector<std::string>& columns = trials.label_columns;
  std::set<std::string> done;
  for (std::size_t c = 2; c < columns.size(); ++c) {
    const auto [key, component] = split_column(columns[c]);
    if (key == "seed" || done.count(key)) continue;
    done.insert(key);
    if (component < 0) {
      add_scalar(trials, key, c, out);
      continue;
    }
    std::size_t first[3] = {columns.size(), columns.size(), columns.size()};
    for (std::size_t k = c; k < columns.size(); ++k) {
      const auto [other, i] = split_column(columns[k]);
      if (other == key && i >= 0) first[i] = k;
    }
    add_ball(trials, key, first, out);
  }
  return out;
}

std::vector<double> completed_values(const StudyRows& trials, MetricId id) {
  std::vector<double> out;
  for (const StudyRow& row : trials.rows) {
    out.push_back(row.completed() ? metric_value(*row.metrics, id) : kNaN);
  }
  return out;
}

SweepAnalysis analyse_sweep(const StudyRows& trials, const std::vector<MetricLimit>& limits) {
  SweepAnalysis a;
  a.axes = sweep_axes(trials);
  for (const MetricId id : sweep_metrics(limits)) {
    const std::vector<double> y = completed_values(trials, id);
    const bool varies = spread_beyond_rounding(y);
    (varies ? a.metrics : a.constant).push_back(id);
    if (!varies) continue;
    for (std::size_t k = 0; k < a.axes.size(); ++k) {
      std::vector<double> xs, ys;
      pairs_of(a.axes[k].values, y, xs, ys);
      const int bins = first_order_bins(xs.size());
      a.influence.push_back({id, k, static_cast<int>(xs.size()), spearman(xs, ys),
                             bins ? first_order_index(xs, ys, bins) : kNaN, bins});
    }
  }
  for (const MetricLimit& l : limits) {
    const std::vector<double> y = completed_values(trials, l.metric);
    for (std::size_t k = 0; k < a.axes.size(); ++k) {
      if (a.axes[k].component >= 0) continue;
      a.reach.push_back({l, k, limit_reach(a.axes[k].values, y, l)});
    }
  }
  return a;
}

const MetricLimit* limit_of(const std::vector<MetricLimit>& limits, MetricId metric) {
  const auto it = std::find_if(limits.begin(), limits.end(),
                               [&](const MetricLimit& l) { return l.metric == metric; });
  return it == limits.end() ? nullptr : &*it;
}

std::string limit_text(const MetricLimit& l) {
  std::string out;
  if (l.has_min) out = "min " + stat_text(l.min);
  if (l.has_max) out += (out.empty() ? "max " : ", max ") + stat_text(l.max);
  return out;
}

const char* held_text(LimitReach::Held held) {
  switch (held) {
    case LimitReach::Held::up_to:
      return "up to";
    case LimitReach::Held::throughout:
      return "throughout";
    case LimitReach::Held::not_at_all:
      return "not at all";
  }
  return "";
}

json analysis_json(const SweepAnalysis& a) {
  json axes = json::array(), influence = json::array(), reach = json::array();
  for (const SweepAxis& x : a.axes) {
    axes.push_back({{"name", x.name},
                    {"key", x.key},
                    {"label", x.label},
                    {"unit", x.unit},
                    {"component", x.component},
                    {"ball", x.ball}});
  }
  for (const MetricInfluence& i : a.influence) {
    influence.push_back({{"metric", metric(i.metric).name},
                         {"parameter", a.axes[i.axis].name},
                         {"trials", i.trials},
                         {"spearman", number(i.spearman)},
                         {"first_order", number(i.first_order)},
                         {"bins", i.bins}});
  }
  for (const LimitReachOf& r : a.reach) {
    json limit = json::object();
    if (r.limit.has_min) limit["min"] = r.limit.min;
    if (r.limit.has_max) limit["max"] = r.limit.max;
    reach.push_back(
        {{"metric", metric(r.limit.metric).name},
         {"limit", limit},
         {"parameter", a.axes[r.axis].name},
         {"held", std::isfinite(r.reach.x) ? held_text(r.reach.held) : "too few trials"},
         {"value", number(r.reach.x)},
         {"low", number(r.reach.low)},
         {"high", number(r.reach.high)},
         {"first_window_end", number(r.reach.first_x)},
         {"first_window_value", number(r.reach.first_value)},
         {"largest", number(r.reach.last_x)},
         {"trials", r.reach.trials},
         {"window", r.reach.window},
         {"resamples", r.reach.resamples}});
  }
  return {{"parameters", axes}, {"influence", influence}, {"limit_reach", reach}};
}

}  // namespace ppfc::app
