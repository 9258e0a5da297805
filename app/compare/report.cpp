#include "compare/report.hpp"

#include <cmath>
#include <sstream>

#include "compare/compare.hpp"
#include "metrics/metric_facts.hpp"

namespace ppfc::app {

namespace {

// a column of compare.md: a metric of the registry, which gives its title
// and which seed is the worst
struct Column {
  const char* key;
  bool mean_only = false;     // not the controller's doing (a floor): the mean alone
  bool when_present = false;  // only when a row has the metric
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"tracking_rms_mm"},
      {"tracking_max_mm"},
      {"position_rms_mm"},
      {"position_floor_rms_mm", true},
      {"angle_rms_deg"},
      {"layer_height_rms_error_mm"},
      {"bead_placement_rms_mm", false, true},
      {"bead_on_target", false, true},
      {"true_gap_rms_error_mm", false, true},
      {"speed_along_path_p5_mm_s"},
      {"speed_along_path_p95_mm_s"},
      {"backtrack_mm"},
      {"path_coverage"},
      {"bead_volume_cv"},
      {"solve_time_p99_ms"},
  };
  return c;
}

// the mean of a metric over a group's seeds, NaN without a value
double mean(const RunGroups& g, const std::string& s, const std::string& c,
            const std::string& key) {
  return mean_of(g.values(s, c, "", key));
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

// a row per scenario and controller, a cell per column
void table(std::ostringstream& md, const std::vector<RunRow>& rows, const RunGroups& g) {
  md << "| scenario | controller |";
  const std::vector<Column> shown = shown_columns(rows);
  for (const Column& c : shown) md << ' ' << metric_title(metric(c.key)) << " |";
  md << " outcomes |\n|---|---|";
  for (std::size_t i = 0; i < shown.size(); ++i) md << "---|";
  md << "---|\n";
  for (const std::string& s : g.scenarios) {
    for (const std::string& c : g.controllers) {
      const std::vector<const RunRow*>* group = g.find(s, c);
      if (!group) continue;
      md << "| " << s << " | " << c << " |";
      for (const Column& column : shown) {
        const std::vector<double> v = metric_values(*group, column.key);
        md << ' '
           << (column.mean_only ? number_text(mean_of(v))
                                : mean_and_worst(v, metric(column.key).better))
           << " |";
      }
      md << ' ' << outcome_counts(*group) << " |\n";
    }
  }
}

// one judged metric of one scenario: the best controller in bold and the
// others' means; a metric neither way better names no best
std::string best_of(const RunGroups& g, const std::string& s, const MetricFacts& m) {
  std::string best, others;
  double best_value = std::nan("");
  for (const std::string& c : g.controllers) {
    const double v = mean(g, s, c, m.name);
    if (!std::isfinite(v)) continue;
    if (m.better != Better::neither && (best.empty() || is_better(m.better, v, best_value))) {
      if (!best.empty()) others += ", " + best + " " + number_text(best_value);
      best = c;
      best_value = v;
    } else {
      others += ", " + c + " " + number_text(v);
    }
  }
  if (m.better == Better::neither) {
    return others.empty() ? "no runs with metrics" : others.substr(2) + " (neither is better)";
  }
  if (best.empty()) return "no runs with metrics";
  std::string text = "**" + best + "** (" + number_text(best_value) + others + ")";
  if (best == "clik" && g.has_controller("paper")) text += ", CLIK beats the PPFC";
  return text;
}

void best_lines(std::ostringstream& md, const RunGroups& g,
                const std::vector<std::string>& judged) {
  md << "\nBest (the mean over the seeds, lower or higher as `ppfc-sim metrics` says):\n\n";
  for (const std::string& s : g.scenarios) {
    md << "- " << s << ":";
    for (std::size_t i = 0; i < judged.size(); ++i) {
      const MetricFacts& m = metric(judged[i]);
      md << (i == 0 ? " " : "; ") << m.label << ": " << best_of(g, s, m);
    }
    md << "\n";
  }
}

// the baseline against each PPFC, metric by metric (none neither way better)
void baseline_lines(std::ostringstream& md, const RunGroups& g,
                    const std::vector<std::string>& judged) {
  md << "\nCLIK against each PPFC (the better mean wins):\n\n";
  for (const std::string& s : g.scenarios) {
    if (!g.find(s, "clik")) continue;
    for (const std::string& c : g.controllers) {
      if (c == "clik" || !g.find(s, c)) continue;
      std::string wins, losses;
      for (const std::string& key : judged) {
        const MetricFacts& m = metric(key);
        const double b = mean(g, s, "clik", key), v = mean(g, s, c, key);
        if (!is_better(m.better, b, v) && !is_better(m.better, v, b)) continue;
        std::string& list = is_better(m.better, b, v) ? wins : losses;
        list += (list.empty() ? "" : ", ") + m.label + " (" + number_text(b) + " against " +
                number_text(v) + ")";
      }
      md << "- " << s << ", clik against " << c << ": "
         << (wins.empty() ? "better on none" : "**better** on " + wins)
         << (losses.empty() ? "" : "; worse on " + losses) << "\n";
    }
  }
}

}  // namespace

const std::vector<std::string>& compare_judged() {
  static const std::vector<std::string> judged = {"tracking_rms_mm", "angle_rms_deg",
                                                  "layer_height_rms_error_mm", "path_completion"};
  return judged;
}

std::string compare_markdown(const std::vector<RunRow>& rows,
                             const std::vector<std::string>& judged) {
  const RunGroups g(rows);
  std::ostringstream md;
  md << "# ppfc-sim compare\n\n"
     << "Each cell: the mean over the seeds, and the worst seed in brackets (the largest, or the "
     << "smallest where higher is better; both ends where neither is).\n\n";
  table(md, rows, g);
  best_lines(md, g, judged);
  if (g.has_controller("clik")) baseline_lines(md, g, judged);
  return md.str();
}

}  // namespace ppfc::app
