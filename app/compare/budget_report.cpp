#include "compare/budget_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "compare/budget.hpp"

namespace ppfc::app {

namespace {

// the labels of the rows in the order they first appear
struct Groups {
  std::vector<std::string> scenarios, controllers, sources;
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const RunRow*>> runs;
  std::map<std::string, std::vector<const RunRow*>> by_controller;

  explicit Groups(const std::vector<RunRow>& rows) {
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

  std::vector<double> values(const std::string& scenario, const std::string& controller,
                             const std::string& source, const std::string& key) const {
    const auto it = runs.find({scenario, controller, source});
    return it == runs.end() ? std::vector<double>{} : metric_values(it->second, key);
  }
};

bool any_row_has(const std::vector<RunRow>& rows, const std::string& key) {
  for (const RunRow& r : rows) {
    if (r.metrics.is_object() && r.metrics.contains(key) && r.metrics[key].is_number()) return true;
  }
  return false;
}

std::string signed_text(double v) { return (v >= 0 ? "+" : "") + number_text(v); }

// below an attributed table: the dominant source, and the sources' increments
// (how much worse than none each source's mean is) against all's
void attribution(std::ostringstream& md, const Groups& g, const BudgetMetric& metric) {
  for (const std::string& s : g.scenarios) {
    for (const std::string& c : g.controllers) {
      md << "- " << s << ", " << c << ": ";
      const double none = mean_of(g.values(s, c, kSourceNone, metric.key));
      if (!std::isfinite(none)) {
        md << "no value for none\n";
        continue;
      }
      const auto increment = [&](const std::string& source) {
        const double m = mean_of(g.values(s, c, source, metric.key));
        return metric.higher_is_better ? none - m : m - none;
      };
      std::string dominant;
      double largest = 0, sum_of_squares = 0;
      for (const std::string& source : g.sources) {
        if (source == kSourceNone || source == kSourceAll) continue;
        const double d = increment(source);
        if (!std::isfinite(d)) continue;
        sum_of_squares += d * d;
        if (dominant.empty() || d > largest) {
          dominant = source;
          largest = d;
        }
      }
      if (dominant.empty()) {
        md << "no source with a value\n";
        continue;
      }
      md << "dominant source **" << dominant << "** (" << signed_text(largest)
         << " over none); root-sum-square of the sources' increments "
         << number_text(std::sqrt(sum_of_squares)) << ", all's increment "
         << signed_text(increment(kSourceAll)) << "\n";
    }
  }
}

void metric_table(std::ostringstream& md, const std::vector<RunRow>& rows, const Groups& g,
                  const BudgetMetric& metric) {
  md << "## " << metric.title << "\n\n";
  if (!any_row_has(rows, metric.key)) {
    md << "`" << metric.key << "` is not in these runs' metrics.json.\n\n";
    return;
  }
  md << "| scenario | source |";
  for (const std::string& c : g.controllers) md << ' ' << c << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < g.controllers.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& s : g.scenarios) {
    for (const std::string& source : g.sources) {
      md << "| " << s << " | " << source << " |";
      for (const std::string& c : g.controllers) {
        md << ' ' << mean_and_worst(g.values(s, c, source, metric.key), metric.higher_is_better)
           << " |";
      }
      md << "\n";
    }
  }
  md << "\n";
  if (!metric.attributed) return;
  attribution(md, g, metric);
  md << "\n";
}

}  // namespace

const std::vector<BudgetMetric>& budget_metrics() {
  static const std::vector<BudgetMetric> m = {
      {"bead_placement_rms_mm", "bead placement rms (mm)", false, true},
      {"bead_placement_max_mm", "bead placement max (mm)", false, true},
      {"bead_on_target", "bead on target (0-1)", true, true},
      {"true_gap_rms_error_mm", "true gap rms error (mm)", false, true},
      {"true_gap_max_error_mm", "true gap max error (mm)", false, true},
      {"true_angle_rms_deg", "true angle rms (deg)", false, true},
      {"true_angle_max_deg", "true angle max (deg)", false, true},
      {"tracking_rms_mm", "tracking rms (mm), the robot's view", false, false},
      {"angle_rms_deg", "angle rms (deg), the robot's view", false, false},
      {"layer_height_rms_error_mm", "layer height rms error (mm), the robot's view", false, false},
  };
  return m;
}

std::string budget_markdown(const std::vector<RunRow>& rows,
                            const std::vector<BudgetMetric>& metrics, const std::string& preset) {
  const Groups g(rows);
  std::ostringstream md;
  md << "# ppfc-sim budget\n\n"
     << "Preset: " << preset << ". Sources: none (no error: the calibration zeroed, nothing of "
     << "the preset), calibration (the scenario's calibration error, or the preset's), each "
     << "other section of the preset alone, all (the calibration and the whole preset). "
     << "Each cell: the mean over the seeds, and the worst seed in brackets (the largest; the "
     << "smallest where higher is better). A source's increment: its mean minus none's (none's "
     << "minus its own where higher is better).\n\n";
  for (const BudgetMetric& metric : metrics) metric_table(md, rows, g, metric);

  md << "## Runs\n\n";
  for (const std::string& c : g.controllers) {
    const std::vector<const RunRow*>& runs = g.by_controller.at(c);
    md << "- " << c << ": " << outcome_counts(runs) << "; nozzle contacts "
       << metric_total(runs, "nozzle_contacts") << ", joint limit violations "
       << metric_total(runs, "joint_limit_violations") << ", velocity limit violations "
       << metric_total(runs, "velocity_limit_violations") << "\n";
  }
  return md.str();
}

}  // namespace ppfc::app
