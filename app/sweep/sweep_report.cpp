#include "sweep/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/sweep_stats.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

// the parameters a ranking names; the others it sums up
constexpr std::size_t kRanked = 3;

std::string unit_after(const std::string& unit) {
  return unit.empty() || unit == "1" || unit == "count" ? "" : " " + unit;
}

// "bead placement rms <= 0.3 mm", "path coverage >= 0.95", "nozzle contacts <= 0"
std::string limit_words(const MetricLimit& l) {
  const MetricFacts& m = metric(l.metric);
  const std::string unit = unit_after(m.unit);
  if (l.has_min && l.has_max) {
    return m.label + " within " + stat_text(l.min) + "-" + stat_text(l.max) + unit;
  }
  return m.label + (l.has_max ? " <= " + stat_text(l.max) : " >= " + stat_text(l.min)) + unit;
}

// the order of a metric's influences: by first-order index, by |rho| without one
std::vector<const MetricInfluence*> ranked(const SweepAnalysis& a, MetricId id) {
  std::vector<const MetricInfluence*> out;
  for (const MetricInfluence& i : a.influence) {
    if (i.metric == id) out.push_back(&i);
  }
  const auto key = [](const MetricInfluence* i) {
    if (std::isfinite(i->first_order)) return 2.0 + i->first_order;
    return std::isfinite(i->spearman) ? std::abs(i->spearman) : -1.0;
  };
  std::stable_sort(out.begin(), out.end(), [&](auto* p, auto* q) { return key(p) > key(q); });
  return out;
}

// the trend's window over the completed trials
int trend_window_of(const StudyRows& trials) {
  return trend_window(static_cast<std::size_t>(std::count_if(
      trials.rows.begin(), trials.rows.end(), [](const StudyRow& r) { return r.completed(); })));
}

std::string counts_text(const StudyRows& trials) {
  return std::to_string(trials.rows.size()) + " trials, " + std::to_string(trials.failures()) +
         " not completed";
}

// a sentence per limit and parameter; one for the limits that hold throughout every parameter
std::string reach_sentences(const SweepAnalysis& a) {
  std::string text, everywhere;
  int held = 0;
  for (const LimitReachOf& r : a.reach) {
    const auto same = [&](const LimitReachOf& o) { return o.limit.metric == r.limit.metric; };
    const bool throughout = std::all_of(a.reach.begin(), a.reach.end(), [&](const auto& o) {
      return !same(o) || o.reach.held == LimitReach::Held::throughout;
    });
    if (!throughout) {
      text += "\n- " + reach_sentence(a, r);
    } else if (&*std::find_if(a.reach.begin(), a.reach.end(), same) == &r) {
      everywhere += (held++ ? ", " : "") + limit_words(r.limit);
    }
  }
  if (held) {
    text += "\n- " + everywhere + (held > 1 ? " hold" : " holds") +
            " at p95 over the whole range of every parameter drawn.";
  }
  return text;
}

// the paragraphs before the tables
std::string report_text(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                        const SweepAnalysis& a) {
  std::string text = counts_text(trials) + ".";
  if (!a.reach.empty()) {
    text +=
        "\n\nWhat holds at p95 (at most 5 % of the trials at a value beyond the limit, that "
        "share fit non-decreasing in the value; a trial that did not complete beyond every "
        "limit; the interval a bootstrap over the trials):\n";
    text += reach_sentences(a);
  } else if (limits.empty()) {
    text += " The sweep file has no limits.";
  }
  if (!a.influence.empty()) {
    text +=
        "\n\nWhich parameter moves which metric (S: first-order index Var(E[Y|X])/Var(Y) "
        "over equal-count bins, less the bins' noise; rho: Spearman's rank correlation; "
        "over the completed trials; a ball's magnitude and its components share their "
        "variance, so their indices do not add up):\n";
    for (const MetricId m : a.metrics) text += "\n- " + ranking_sentence(a, m);
  }
  if (!a.constant.empty()) {
    text += "\n\nThe same in every completed trial:";
    for (std::size_t i = 0; i < a.constant.size(); ++i) {
      const std::vector<double> v = completed_values(trials, a.constant[i]);
      const auto it = std::find_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
      text += std::string(i ? ", " : " ") + metric(a.constant[i]).label + " " +
              (it == v.end() ? "(no value)" : stat_text(*it));
    }
    text += ".";
  }
  return text;
}

}  // namespace

std::string reach_sentence(const SweepAnalysis& a, const LimitReachOf& r) {
  const SweepAxis& ax = a.axes[r.axis];
  const std::string unit = unit_after(ax.unit);
  const LimitReach& x = r.reach;
  const std::string head = limit_words(r.limit);
  if (!std::isfinite(x.x)) {
    return head + ": too few trials against " + ax.words + " (" + std::to_string(x.trials) + ")";
  }
  const std::string trials =
      std::to_string(x.trials) + " trials, " + std::to_string(x.resamples) + " resamples";
  const std::string interval = short_text(x.low) + "-" + short_text(x.high) + unit;
  switch (x.held) {
    case LimitReach::Held::up_to:
      return head + " holds at p95 up to " + short_text(x.x) + unit + " of " + ax.words +
             " (95 % interval " + interval + "; " + trials + ").";
    case LimitReach::Held::throughout:
      return head + " holds at p95 over all of " + ax.words + " drawn (up to " +
             short_text(x.last_x) + unit + "; " + trials + ").";
    case LimitReach::Held::not_at_all:
      return head + " fails at p95 already at the smallest " + ax.words + " drawn (the " +
             std::to_string(x.window) + " smallest, up to " + short_text(x.first_x) + unit +
             ", read " + short_text(x.first_value) + unit_after(metric(r.limit.metric).unit) +
             "; " + trials + ").";
  }
  return head;
}

std::string ranking_sentence(const SweepAnalysis& a, MetricId id) {
  std::string out = metric_title(metric(id)) + ": ";
  const std::vector<const MetricInfluence*> order = ranked(a, id);
  // the first three by name, the others in a clause
  const std::size_t named = std::min<std::size_t>(order.size(), kRanked);
  for (std::size_t k = 0; k < named; ++k) {
    const MetricInfluence& i = *order[k];
    const std::string index =
        std::isfinite(i.first_order) ? "S " + short_text(i.first_order) + ", " : "";
    const char* joint = k == 0 ? "" : k == 1 ? ", then " : ", ";
    out += joint + a.axes[i.axis].words + " (" + index + "rho " + number_text("%+.2f", i.spearman) +
           ")";
  }
  if (order.size() > named) {
    double s = 0, rho = 0;
    for (std::size_t k = named; k < order.size(); ++k) {
      s = std::max(s, std::isfinite(order[k]->first_order) ? order[k]->first_order : 0.0);
      rho = std::max(rho, std::isfinite(order[k]->spearman) ? std::abs(order[k]->spearman) : 0.0);
    }
    out += "; the other " + std::to_string(order.size() - named) + " at S <= " + short_text(s) +
           ", |rho| <= " + short_text(rho);
  }
  return out + ".";
}

Table reach_table(const SweepAnalysis& a) {
  Table t{{"limit", "parameter", "p95 within", "up to", "95 % interval", "trials", "window"}, {}};
  for (const LimitReachOf& r : a.reach) {
    const LimitReach& x = r.reach;
    const bool none = !std::isfinite(x.x);
    t.rows.push_back({limit_words(r.limit), a.axes[r.axis].label, none ? "-" : held_text(x.held),
                      stat_text(x.x), none ? "-" : stat_text(x.low) + " - " + stat_text(x.high),
                      std::to_string(x.trials), std::to_string(x.window)});
  }
  return t;
}

Table influence_table(const SweepAnalysis& a) {
  Table t{{"influence on (rho / S)"}, {}};
  for (const SweepAxis& ax : a.axes) t.header.push_back(ax.label);
  for (const MetricId m : a.metrics) {
    std::vector<std::string> row = {metric_title(metric(m))};
    for (const MetricInfluence& i : a.influence) {
      if (i.metric == m)
        row.push_back(number_text("%+.2f", i.spearman) + " / " + short_text(i.first_order));
    }
    t.rows.push_back(row);
  }
  return t;
}

Table sweep_summary_table(const StudyRows& trials, const std::vector<MetricLimit>& limits) {
  Table t{{"metric", "trials", "mean", "std", "p5", "p50", "p95", "max", "limit", "beyond it"}, {}};
  for (const MetricId id : sweep_metrics(limits)) {
    const std::vector<double> v = metric_values(trials.rows, id);
    const SampleStats s = sample_stats(v);
    const MetricLimit* l = limit_of(limits, id);
    const auto stat = [&](double x) { return s.count ? stat_text(x) : std::string("-"); };
    const long beyond =
        l ? std::count_if(v.begin(), v.end(), [&](double x) { return breaks(*l, x); }) : 0;
    t.rows.push_back({metric_title(metric(id)), std::to_string(s.count), stat(s.mean), stat(s.std),
                      stat(s.p5), stat(s.p50), stat(s.p95), stat(s.max), l ? limit_text(*l) : "-",
                      l ? std::to_string(beyond) : "-"});
  }
  return t;
}

Chart sweep_chart(const StudyRows& trials, const std::vector<MetricLimit>& limits,
                  const std::string& title) {
  return sweep_chart(trials, limits, analyse_sweep(trials, limits), title);
}

std::string write_sweep_report(const fs::path& dir, const StudyRows& trials,
                               const std::string& name, const std::vector<MetricLimit>& limits,
                               const SweepAnalysis& a) {
  std::string tables;
  if (!a.reach.empty()) tables += markdown_table(reach_table(a)) + "\n";
  if (!a.influence.empty()) tables += markdown_table(influence_table(a)) + "\n";
  tables += markdown_table(sweep_summary_table(trials, limits));
  const std::string summary =
      write_summary_md(dir, "ppfc-sim sweep " + name, report_text(trials, limits, a), tables);
  const std::string title = "sweep " + name + ": " + counts_text(trials) +
                            "; a point a trial, the line the running median of the " +
                            std::to_string(trend_window_of(trials)) +
                            " nearest, the band their p5-p95";
  write_chart(sweep_chart(trials, limits, a, title), dir / kSweepPng);
  return summary;
}

}  // namespace ppfc::app
