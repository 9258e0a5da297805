#include "compare/compare_markdown.hpp"

#include <cmath>
#include <sstream>

#include "metrics/metric_facts.hpp"

namespace ppfc::app {

namespace {

// a column of compare.md: a metric of the registry, which gives its title
// and which seed is the worst
struct Column {
  MetricId id;
  bool mean_only = false;  // not the controller's doing (a floor): the mean alone
};

const std::vector<Column>& columns() {
  using M = MetricId;
  static const std::vector<Column> c = {
      {M::tracking_rms_mm},
      {M::tracking_max_mm},
      {M::position_rms_mm},
      {M::position_floor_rms_mm, true},
      {M::angle_rms_deg},
      {M::layer_height_rms_error_mm},
      {M::bead_placement_rms_mm},
      {M::bead_on_target},
      {M::true_gap_rms_error_mm},
      {M::speed_along_path_p5_mm_s},
      {M::speed_along_path_p95_mm_s},
      {M::backtrack_mm},
      {M::path_coverage},
      {M::bead_volume_cv},
      {M::solve_time_p99_ms},
  };
  return c;
}

// the mean of a metric over a group's seeds, NaN without a value
double mean(const RunGroups& g, const std::string& s, const std::string& c, MetricId id) {
  return mean_of(g.values(s, c, "", id));
}

// a row per scenario and controller, a cell per column
void table(std::ostringstream& md, const RunGroups& g) {
  md << "| scenario | controller |";
  const std::vector<Column>& shown = columns();
  for (const Column& c : shown) md << ' ' << metric_title(metric(c.id)) << " |";
  md << " outcomes |\n|---|---|";
  for (std::size_t i = 0; i < shown.size(); ++i) md << "---|";
  md << "---|\n";
  for (const std::string& s : g.scenarios) {
    for (const std::string& c : g.controllers) {
      const std::vector<const StudyRow*>* group = g.find(s, c);
      if (!group) continue;
      md << "| " << s << " | " << c << " |";
      for (const Column& column : shown) {
        const std::vector<double> v = metric_values(*group, column.id);
        md << ' '
           << (column.mean_only ? number_text(mean_of(v))
                                : mean_and_worst(v, metric(column.id).better))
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
    const double v = mean(g, s, c, m.id);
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

void best_lines(std::ostringstream& md, const RunGroups& g, const std::vector<MetricId>& judged) {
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
                    const std::vector<MetricId>& judged) {
  md << "\nCLIK against each PPFC (the better mean wins):\n\n";
  for (const std::string& s : g.scenarios) {
    if (!g.find(s, "clik")) continue;
    for (const std::string& c : g.controllers) {
      if (c == "clik" || !g.find(s, c)) continue;
      std::string wins, losses;
      for (const MetricId id : judged) {
        const MetricFacts& m = metric(id);
        const double b = mean(g, s, "clik", id), v = mean(g, s, c, id);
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

const std::vector<MetricId>& compare_judged() {
  static const std::vector<MetricId> judged = {MetricId::tracking_rms_mm, MetricId::angle_rms_deg,
                                               MetricId::layer_height_rms_error_mm,
                                               MetricId::path_completion};
  return judged;
}

std::string compare_markdown(const StudyRows& rows, const std::vector<MetricId>& judged) {
  const RunGroups g(rows);
  std::ostringstream md;
  md << "# ppfc-sim compare\n\n"
     << "Each cell: the mean over the seeds, and the worst seed in brackets (the largest, or the "
     << "smallest where higher is better; both ends where neither is).\n\n";
  table(md, g);
  best_lines(md, g, judged);
  if (g.has_controller("clik")) baseline_lines(md, g, judged);
  return md.str();
}

}  // namespace ppfc::app
