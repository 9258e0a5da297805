#include "compare/run_groups.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace ppfc::app {

long long metric_total(const std::vector<const StudyRow*>& group, MetricId id) {
  long long sum = 0;
  for (const StudyRow* r : group) {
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

RunGroups::RunGroups(const StudyRows& rows) {
  const auto add = [](std::vector<std::string>& names, const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  const std::size_t scenario = rows.label_index("scenario");
  const std::size_t controller = rows.label_index("controller");
  const bool has_source = rows.has_label("source");
  const std::size_t source = has_source ? rows.label_index("source") : 0;
  for (const StudyRow& r : rows.rows) {
    const std::string& s = r.labels.at(scenario);
    const std::string& c = r.labels.at(controller);
    const std::string e = has_source ? r.labels.at(source) : "";
    add(scenarios, s);
    add(controllers, c);
    add(sources, e);
    runs[{s, c, e}].push_back(&r);
    by_controller[c].push_back(&r);
  }
}

bool RunGroups::has_controller(const std::string& controller) const {
  return by_controller.count(controller) > 0;
}

const std::vector<const StudyRow*>* RunGroups::find(const std::string& scenario,
                                                    const std::string& controller,
                                                    const std::string& source) const {
  const auto it = runs.find({scenario, controller, source});
  return it == runs.end() ? nullptr : &it->second;
}

std::vector<double> RunGroups::values(const std::string& scenario, const std::string& controller,
                                      const std::string& source, MetricId id) const {
  const std::vector<const StudyRow*>* group = find(scenario, controller, source);
  return group ? metric_values(*group, id) : std::vector<double>{};
}

std::string outcome_counts(const std::vector<const StudyRow*>& group) {
  std::map<std::string, int> counts;
  int completed = 0;
  for (const StudyRow* r : group) {
    const std::string o = r->metrics ? outcome_text(r->metrics->outcome) : "error";
    if (r->completed()) {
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
