#include "compare/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "common/csv.hpp"
#include "compare/compare.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

namespace {

using nlohmann::json;

std::string number(double v) {
  if (!std::isfinite(v)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// the values of one metric over the runs of a group that have metrics
std::vector<double> values(const std::vector<const CompareRow*>& group, const std::string& key) {
  std::vector<double> out;
  for (const CompareRow* r : group) {
    if (r->metrics.is_object() && r->metrics.contains(key) && r->metrics[key].is_number()) {
      out.push_back(r->metrics[key].get<double>());
    }
  }
  return out;
}

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// "mean (max worst)", the worst being the largest (or, low_is_worse, the smallest)
std::string mean_and_worst(const std::vector<double>& v, bool low_is_worse = false) {
  if (v.empty()) return "n/a";
  if (v.size() == 1) return number(v[0]);
  const double worst =
      low_is_worse ? *std::min_element(v.begin(), v.end()) : *std::max_element(v.begin(), v.end());
  return number(mean_of(v)) + " (" + (low_is_worse ? "min " : "max ") + number(worst) + ")";
}

// "5/5 completed", "3/5 completed, 2 lost_path"
std::string outcomes(const std::vector<const CompareRow*>& group) {
  std::map<std::string, int> counts;
  int completed = 0;
  for (const CompareRow* r : group) {
    std::string o = r->metrics.is_object() ? r->metrics.value("outcome", "") : "error";
    if (o == "completed") {
      ++completed;
    } else {
      ++counts[o];
    }
  }
  std::string text = std::to_string(completed) + "/" + std::to_string(group.size()) + " completed";
  for (const auto& [o, n] : counts) text += ", " + std::to_string(n) + " " + o;
  return text;
}

struct Column {
  const char* title;
  const char* key;
  enum { worst_high, worst_low, mean_only } style;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"tracking rms (mm)", "tracking_rms_mm", Column::worst_high},
      {"tracking max (mm)", "tracking_max_mm", Column::worst_high},
      {"position rms (mm)", "position_rms_mm", Column::worst_high},
      {"its floor (mm)", "position_floor_rms_mm", Column::mean_only},
      {"angle rms (deg)", "angle_rms_deg", Column::worst_high},
      {"layer height rms error (mm)", "layer_height_rms_error_mm", Column::worst_high},
      {"speed along path p5 (mm/s)", "speed_along_path_p5_mm_s", Column::worst_low},
      {"p95 (mm/s)", "speed_along_path_p95_mm_s", Column::worst_high},
      {"backtrack (mm)", "backtrack_mm", Column::worst_high},
      {"coverage", "path_coverage", Column::worst_low},
      {"bead volume cv", "bead_volume_cv", Column::worst_high},
      {"solve p99 (ms)", "solve_time_p99_ms", Column::worst_high},
  };
  return c;
}

}  // namespace

std::string compare_csv(const std::vector<CompareRow>& rows) {
  const std::vector<std::string> header = compare_columns();
  std::string out;
  out += csv_row(header) + '\n';
  for (const CompareRow& r : rows) {
    std::vector<std::string> cells = {r.scenario, r.controller, std::to_string(r.seed), r.run_dir};
    for (std::size_t c = 4; c < header.size(); ++c) {
      if (r.metrics.is_object() && r.metrics.contains(header[c])) {
        cells.push_back(metric_text(r.metrics[header[c]]));
      } else {
        cells.push_back(header[c] == "outcome" ? "error: " + r.error : "");
      }
    }
    out += csv_row(cells) + '\n';
  }
  return out;
}

std::string compare_markdown(const std::vector<CompareRow>& rows) {
  // the groups in the order of the rows
  std::vector<std::string> scenarios, controllers;
  std::map<std::pair<std::string, std::string>, std::vector<const CompareRow*>> groups;
  for (const CompareRow& r : rows) {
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
  for (const Column& c : columns()) md << ' ' << c.title << " |";
  md << " outcomes |\n|---|---|";
  for (std::size_t i = 0; i < columns().size(); ++i) md << "---|";
  md << "---|\n";
  for (const std::string& s : scenarios) {
    for (const std::string& c : controllers) {
      const auto it = groups.find({s, c});
      if (it == groups.end()) continue;
      md << "| " << s << " | " << c << " |";
      for (const Column& column : columns()) {
        const std::vector<double> v = values(it->second, column.key);
        md << ' '
           << (column.style == Column::mean_only
                   ? (v.empty() ? std::string("n/a") : number(mean_of(v)))
                   : mean_and_worst(v, column.style == Column::worst_low))
           << " |";
      }
      md << ' ' << outcomes(it->second) << " |\n";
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
        const double m = mean_of(values(it->second, key));
        if (!std::isfinite(m)) continue;
        if (best.empty() || m < best_value) {
          if (!best.empty()) others += ", " + best + " " + number(best_value);
          best = c;
          best_value = m;
        } else {
          others += ", " + c + " " + number(m);
        }
      }
      md << (first ? " " : "; ") << title << ": ";
      first = false;
      if (best.empty()) {
        md << "no runs with metrics";
        continue;
      }
      md << "**" << best << "** (" << number(best_value) << others << ")";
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
        const double b = mean_of(values(baseline->second, key));
        const double m = mean_of(values(it->second, key));
        if (!std::isfinite(b) || !std::isfinite(m) || b == m) continue;
        std::string& list = b < m ? wins : losses;
        list += std::string(list.empty() ? "" : ", ") + title + " (" + number(b) + " against " +
                number(m) + ")";
      }
      md << "- " << s << ", clik against " << c << ": "
         << (wins.empty() ? "better on none" : "**better** on " + wins)
         << (losses.empty() ? "" : "; worse on " + losses) << "\n";
    }
  }
  return md.str();
}

std::vector<std::string> compare_columns() {
  std::vector<std::string> out = {"scenario", "controller", "seed", "run_dir"};
  const nlohmann::json metrics = to_json(RunMetrics{});
  for (const auto& [key, value] : metrics.items()) {
    if (key == "seed" || key == "scenario") continue;  // columns already
    out.push_back(key);
  }
  return out;
}

}  // namespace ppfc::app
