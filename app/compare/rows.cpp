#include "compare/rows.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "metrics/metric_cells.hpp"

namespace ppfc::app {

namespace {

// a label column's cell, or false when name is a metric
bool label_cell(const RunRow& r, const std::string& name, std::string& cell) {
  if (name == "scenario") {
    cell = r.scenario;
  } else if (name == "controller") {
    cell = r.controller;
  } else if (name == "source") {
    cell = r.source;
  } else if (name == "seed") {
    cell = std::to_string(r.seed);
  } else if (name == "run_dir") {
    cell = r.run_dir;
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> run_columns(const std::vector<std::string>& labels) {
  std::vector<std::string> out = labels;
  for (const std::string& c : metric_columns()) out.push_back(c);
  return out;
}

std::vector<std::string> label_cells(const RunRow& row, const std::vector<std::string>& labels) {
  std::vector<std::string> cells(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) label_cell(row, labels[i], cells[i]);
  return cells;
}

std::vector<double> metric_values(const std::vector<const RunRow*>& group, MetricId id) {
  std::vector<double> out;
  for (const RunRow* r : group) {
    if (r->metrics) out.push_back(metric_value(*r->metrics, id));
  }
  return out;
}

long long metric_total(const std::vector<const RunRow*>& group, MetricId id) {
  long long sum = 0;
  for (const RunRow* r : group) {
    if (r->metrics) sum += static_cast<long long>(metric_value(*r->metrics, id));
  }
  return sum;
}

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

std::string number_text(double v) {
  if (!std::isfinite(v)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string mean_and_worst(const std::vector<double>& v, Better better) {
  if (v.empty()) return "n/a";
  if (v.size() == 1) return number_text(v[0]);
  const auto [low, high] = std::minmax_element(v.begin(), v.end());
  const std::string worst = better == Better::lower ? "max " + number_text(*high)
                            : better == Better::higher
                                ? "min " + number_text(*low)
                                : number_text(*low) + " to " + number_text(*high);
  return number_text(mean_of(v)) + " (" + worst + ")";
}

RunGroups::RunGroups(const std::vector<RunRow>& rows) {
  const auto add = [](std::vector<std::string>& names, const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const RunRow& r : rows) {
    add(scenarios, r.scenario);
    add(controllers, r.controller);
    add(sources, r.source);
    runs[{r.scenario, r.controller, r.source}].push_back(&r);
    by_controller[r.controller].push_back(&r);
  }
}

bool RunGroups::has_controller(const std::string& controller) const {
  return by_controller.count(controller) > 0;
}

const std::vector<const RunRow*>* RunGroups::find(const std::string& scenario,
                                                  const std::string& controller,
                                                  const std::string& source) const {
  const auto it = runs.find({scenario, controller, source});
  return it == runs.end() ? nullptr : &it->second;
}

std::vector<double> RunGroups::values(const std::string& scenario, const std::string& controller,
                                      const std::string& source, MetricId id) const {
  const std::vector<const RunRow*>* group = find(scenario, controller, source);
  return group ? metric_values(*group, id) : std::vector<double>{};
}

std::string outcome_counts(const std::vector<const RunRow*>& group) {
  std::map<std::string, int> counts;
  int completed = 0;
  for (const RunRow* r : group) {
    const std::string o = r->metrics ? outcome_text(r->metrics->outcome) : "error";
    if (r->metrics && r->metrics->outcome == Outcome::completed) {
      ++completed;
    } else {
      ++counts[o];
    }
  }
  std::string text = std::to_string(completed) + "/" + std::to_string(group.size()) + " completed";
  for (const auto& [o, n] : counts) text += ", " + std::to_string(n) + " " + o;
  return text;
}

}  // namespace ppfc::app
