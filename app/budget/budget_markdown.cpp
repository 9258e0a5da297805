#include "budget/budget_markdown.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "budget/budget.hpp"
#include "metrics/metric_facts.hpp"

namespace ppfc::app {

namespace {

bool any_row_ran(const StudyRows& rows) {
  return std::any_of(rows.rows.begin(), rows.rows.end(),
                     [](const StudyRow& r) { return r.metrics.has_value(); });
}

std::string signed_text(double v) { return (v >= 0 ? "+" : "") + number_text(v); }

// a wound filled in layers: how flush it ended, after the tables asked for
std::vector<BudgetMetric> with_fill(const StudyRows& rows, std::vector<BudgetMetric> metrics) {
  const bool filled = std::any_of(rows.rows.begin(), rows.rows.end(), [](const StudyRow& r) {
    return r.metrics && r.metrics->fill_volume_ratio > 0.0;
  });
  if (!filled) return metrics;
  using M = MetricId;
  for (const BudgetMetric m : {BudgetMetric{M::fill_rms_error_mm},
                               {M::fill_within_fraction},
                               {M::fill_under_fraction},
                               {M::fill_over_fraction},
                               {M::fill_volume_ratio, false, false},
                               {M::fill_rms_floor_mm}}) {
    metrics.push_back(m);
  }
  return metrics;
}

// below an attributed table: the dominant source, and the sources' increments
// (how much worse than none each source's mean is) against all's
void attribution(std::ostringstream& md, const RunGroups& g, const BudgetMetric& metric) {
  const MetricFacts& facts = app::metric(metric.id);
  for (const std::string& s : g.scenarios) {
    for (const std::string& c : g.controllers) {
      md << "- " << s << ", " << c << ": ";
      const double none = mean_of(g.values(s, c, kSourceNone, metric.id));
      if (!std::isfinite(none)) {
        md << "no value for none\n";
        continue;
      }
      const auto increment = [&](const std::string& source) {
        const double m = mean_of(g.values(s, c, source, metric.id));
        return facts.better == Better::higher  ? none - m
               : facts.better == Better::lower ? m - none
                                               : std::abs(m - none);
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

void metric_table(std::ostringstream& md, const StudyRows& rows, const RunGroups& g,
                  const BudgetMetric& metric) {
  const MetricFacts& facts = app::metric(metric.id);
  const bool robot = !metric.attributed && metric.robot_view;
  md << "## " << metric_title(facts) << (robot ? ", the robot's view" : "") << "\n\n";
  if (!any_row_ran(rows)) {
    md << "`" << facts.name << "` is not in these runs' metrics.json.\n\n";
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
        md << ' ' << mean_and_worst(g.values(s, c, source, metric.id), facts.better) << " |";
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
  using M = MetricId;
  static const std::vector<BudgetMetric> m = {
      {M::bead_placement_rms_mm}, {M::bead_placement_max_mm},
      {M::bead_on_target},        {M::true_gap_rms_error_mm},
      {M::true_gap_max_error_mm}, {M::true_angle_rms_deg},
      {M::true_angle_max_deg},    {M::tracking_rms_mm, false},
      {M::angle_rms_deg, false},  {M::layer_height_rms_error_mm, false},
  };
  return m;
}

std::string budget_markdown(const StudyRows& rows, const std::vector<BudgetMetric>& metrics,
                            const std::string& preset) {
  const RunGroups g(rows);
  std::ostringstream md;
  md << "# ppfc-sim budget\n\n"
     << "Preset: " << preset << ". Sources: none (no error: the calibration zeroed, nothing of "
     << "the preset), calibration (the scenario's calibration error, or the preset's), each "
     << "other section of the preset alone, all (the calibration and the whole preset). "
     << "Each cell: the mean over the seeds, and the worst seed in brackets (the largest; the "
     << "smallest where higher is better). A source's increment: its mean minus none's (none's "
     << "minus its own where higher is better; `ppfc-sim metrics` says which).\n\n";
  for (const BudgetMetric& metric : with_fill(rows, metrics)) metric_table(md, rows, g, metric);

  md << "## Runs\n\n";
  for (const std::string& c : g.controllers) {
    const std::vector<const StudyRow*>& runs = g.by_controller.at(c);
    md << "- " << c << ": " << outcome_counts(runs);
    const char* separator = "; ";
    for (const MetricId id : {MetricId::nozzle_contacts, MetricId::joint_limit_violations,
                              MetricId::velocity_limit_violations}) {
      md << separator << app::metric(id).label << ' ' << metric_total(runs, id);
      separator = ", ";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace ppfc::app
