#pragma once

// The studies' summaries as plain tables: a header and rows of cells, read
// from a study's CSV (or built by it), their statistics computed once
// (metrics/metrics.hpp's sample_stats), and their Markdown, which summary.md
// holds and the terminal shows as it is.

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"

namespace ppfc::app {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // the column's index; throws ppfc::Error naming it when it has none
  std::size_t column(const std::string& name) const;
  bool has(const std::string& name) const;
};

// a CSV's complete rows (csv_row's quoting; a half-written last line left out)
Table read_csv_table(const std::filesystem::path& file);

// a cell as a number: false when it is empty, not a number or not finite
bool cell_number(const std::string& cell, double& value);

// the rows with the same cells in the `by` columns, in the order they first appear
struct RowGroup {
  std::vector<std::string> labels;  // the cells of `by`
  std::vector<std::size_t> rows;
};
std::vector<RowGroup> group_rows(const Table& t, const std::vector<std::string>& by);

// the numbers of one column over some rows (all when rows is empty)
std::vector<double> column_numbers(const Table& t, const std::string& column,
                                   const std::vector<std::size_t>& rows = {});

// the statistics of a column over some rows
SampleStats column_stats(const Table& t, const std::string& column,
                         const std::vector<std::size_t>& rows = {});

// the name a table or a picture gives a metric: its title in the registry
// ("tracking rms (mm)"), or the key itself for a column the registry lacks
inline std::string metric_label(const std::string& name) {
  const MetricFacts* facts = find_metric(name);
  return facts ? metric_title(*facts) : name;
}

// a number as the summaries print it ("%.4g"; "-" when not finite)
std::string stat_text(double v);

// "mean ± std" ("-" without values; the mean alone for one value)
std::string mean_spread_text(const SampleStats& s);

// the table in Markdown, its columns padded so that it reads in a terminal
std::string markdown_table(const Table& t);

// summary.md: "# title", the text, then each table, written atomically into dir
inline constexpr const char* kSummaryMd = "summary.md";
void write_summary_md(const std::filesystem::path& dir, const std::string& title,
                      const std::string& text, const std::string& tables);

}  // namespace ppfc::app
