#pragma once

// The studies' summaries as plain tables: a header and rows of cells, built
// by each study from its typed rows (statistics by metrics/metrics.hpp's
// sample_stats), and their Markdown, which summary.md holds and the terminal
// shows as it is.

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// the name a table or a picture gives a metric: its title in the registry
// ("tracking rms (mm)"), or the key itself for a column the registry lacks
inline std::string metric_label(const std::string& name) {
  const MetricFacts* facts = find_metric(name);
  return facts ? metric_title(*facts) : name;
}

// a number as the summaries print it ("%.4g"; "-" when not finite)
std::string stat_text(double v);

// a number in a printf format ("%+.2f"); "-" when not finite
std::string number_text(const char* format, double v);

// a number as sentences print it ("%.3g"; "-" when not finite)
std::string short_text(double v);

// "mean ± std" ("-" without values; the mean alone for one value)
std::string mean_spread_text(const SampleStats& s);

// the table in Markdown, its columns padded so that it reads in a terminal
std::string markdown_table(const Table& t);

// summary.md: "# title", the text, then each table, written atomically into
// dir; its text (what the command prints at its end)
inline constexpr const char* kSummaryMd = "summary.md";
std::string write_summary_md(const std::filesystem::path& dir, const std::string& title,
                             const std::string& text, const std::string& tables);

}  // namespace ppfc::app
