#include "compare/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "compare/compare.hpp"

namespace ppfc::app {

namespace {

struct Column {
  const char* title;
  const char* key;
  enum { worst_high, worst_low, mean_only } style;
  bool when_present = false;  // only when a row has the metric
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"tracking rms (mm)", "tracking_rms_mm", Column::worst_high},
      {"tracking max (mm)", "tracking_max_mm", Column::worst_high},
      {"position rms (mm)", "position_rms_mm", Column::worst_high},
      {"its floor (mm)", "position_floor_rms_mm", Column::mean_only},
      {"angle rms (deg)", "angle_rms_deg", Column::worst_high},
      {"layer height rms error (mm)", "layer_height_rms_error_mm", Column::worst_high},
      {"bead placement rms (mm)", "bead_placement_rms_mm", Column::worst_high, true},
      {"bead on target", "bead_on_target", Column::worst_low, true},
      {"true gap rms error (mm)", "true_gap_rms_error_mm", Column::worst_high, true},
      {"speed along path p5 (mm/s)", "speed_along_path_p5_mm_s", Column::worst_low},
      {"p95 (mm/s)", "speed_along_path_p95_mm_s", Column::worst_high},
      {"backtrack (mm)", "backtrack_mm", Column::worst_high},
      {"coverage", "path_coverage", Column::worst_low},
      {"bead volume cv", "bead_volume_cv", Column::worst_high},
      {"solve p99 (ms)", "solve_time_p99_ms", Column::worst_high},
  };
  return c;
}

// the columns of compare.md for these rows
std::vector<Column> shown_columns(const std::vector<RunRow>& rows) {
  std::vector<Column> out;
  for (const Column& c : columns()) {
    bool present = !c.when_present;
    for (const RunRow& r : rows) {
      present = present || (r.metrics.is_object() && r.metrics.contains(c.key));
    }
    if (present) out.push_back(c);
  }
  return out;
}

}  // namespace

std::string compare_markdown(const std::vector<RunRow>& rows) {
  // the groups in the order of the rows
  std::vector<std::string> scenarios, controllers;
  std::map<std::pair<std::string, std::string>, std::vector<const RunRow*>> groups;
  for (const RunRow& r : rows) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
    if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end())
      controllers.push_back(r.controller);
    groups[{r.scenario, r.controller}].push_back(&r);
  }

  std::ostringstream md;
  md << "# ppfc-sim compare\n\n"
     << "Each cell: the mean over the seeds, and the worst seed in brackets.\n\n"
     << "| scenario | controller |";
  const std::vector<Column> shown = shown_columns(rows);
  for (const Column& c : shown) md << ' ' << c.title << " |";
  md << " outcomes |\n|---|---|";
  for (std::size_t i = 0; i < shown.size(); ++i) md << "---|";
  md << "---|\n";
  for (const std::string& s : scenarios) {
    for (const std::string& c : controllers) {
      const auto it = groups.find({s, c});
      if (it == groups.end()) continue;
      md << "| " << s << " | " << c << " |";
      for (const Column& column : shown) {
        const std::vector<double> v = metric_values(it->second, column.key);
        md << ' '
           << (column.style == Column::mean_only
                   ? (v.empty() ? std::string("n/a") : number_text(mean_of(v)))
                   : mean_and_worst(v, column.style == Column::worst_low))
           << " |";
      }
      md << ' ' << outcome_counts(it->second) << " |\n";
    }
  }

  // the best controller of each scenario on the three errors (lowest mean)
  md << "\nBest (lowest mean over the seeds):\n\n";
  const std::vector<std::pair<const char*, const char*>> judged = {
      {"tracking rms", "tracking_rms_mm"},
      {"angle rms", "angle_rms_deg"},
      {"layer height rms error", "layer_height_rms_error_mm"}};
  for (const std::string& s : scenarios) {
    md << "- " << s << ":";
    bool first = true;
    for (const auto& [title, key] : judged) {
      std::string best;
      double best_value = std::nan("");
      std::string others;
      for (const std::string& c : controllers) {
        const auto it = groups.find({s, c});
        if (it == groups.end()) continue;
        const double m = mean_of(metric_values(it->second, key));
        if (!std::isfinite(m)) continue;
        if (best.empty() || m < best_value) {
          if (!best.empty()) others += ", " + best + " " + number_text(best_value);
          best = c;
          best_value = m;
        } else {
          others += ", " + c + " " + number_text(m);
        }
      }
      md << (first ? " " : "; ") << title << ": ";
      first = false;
      if (best.empty()) {
        md << "no runs with metrics";
        continue;
      }
      md << "**" << best << "** (" << number_text(best_value) << others << ")";
      if (best == "clik" &&
          std::find(controllers.begin(), controllers.end(), "paper") != controllers.end()) {
        md << ", CLIK beats the PPFC";
      }
    }
    md << "\n";
  }

  // the baseline against each PPFC, metric by metric
  if (std::find(controllers.begin(), controllers.end(), "clik") == controllers.end()) {
    return md.str();
  }
  md << "\nCLIK against each PPFC (lower mean wins):\n\n";
  for (const std::string& s : scenarios) {
    const auto baseline = groups.find({s, "clik"});
    if (baseline == groups.end()) continue;
    for (const std::string& c : controllers) {
      const auto it = groups.find({s, c});
      if (c == "clik" || it == groups.end()) continue;
      std::string wins, losses;
      for (const auto& [title, key] : judged) {
        const double b = mean_of(metric_values(baseline->second, key));
        const double m = mean_of(metric_values(it->second, key));
        if (!std::isfinite(b) || !std::isfinite(m) || b == m) continue;
        std::string& list = b < m ? wins : losses;
        list += std::string(list.empty() ? "" : ", ") + title + " (" + number_text(b) +
                " against " + number_text(m) + ")";
      }
      md << "- " << s << ", clik against " << c << ": "
         << (wins.empty() ? "better on none" : "**better** on " + wins)
         << (losses.empty() ? "" : "; worse on " + losses) << "\n";
    }
  }
  return md.str();
}

}  // namespace ppfc::app
