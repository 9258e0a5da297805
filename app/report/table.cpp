#include "report/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "common/atomic_write.hpp"
#include "common/csv.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

std::size_t Table::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw Error("a table without the column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

bool Table::has(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

Table read_csv_table(const fs::path& file) {
  CsvTable csv = read_csv(file);
  return {std::move(csv.header), std::move(csv.rows)};
}

bool cell_number(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end && *end == '\0' && std::isfinite(value);
}

std::vector<RowGroup> group_rows(const Table& t, const std::vector<std::string>& by) {
  std::vector<std::size_t> columns;
  for (const std::string& name : by) columns.push_back(t.column(name));
  std::vector<RowGroup> groups;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<std::string> labels;
    for (std::size_t c : columns) labels.push_back(t.rows[r][c]);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const RowGroup& g) { return g.labels == labels; });
    if (it == groups.end()) it = groups.insert(groups.end(), RowGroup{labels, {}});
    it->rows.push_back(r);
  }
  return groups;
}

std::vector<double> column_numbers(const Table& t, const std::string& column,
                                   const std::vector<std::size_t>& rows) {
  const std::size_t c = t.column(column);
  std::vector<double> out;
  double v = 0;
  const auto add = [&](std::size_t r) {
    if (cell_number(t.rows[r][c], v)) out.push_back(v);
  };
  if (rows.empty()) {
    for (std::size_t r = 0; r < t.rows.size(); ++r) add(r);
  } else {
    for (std::size_t r : rows) add(r);
  }
  return out;
}

SampleStats column_stats(const Table& t, const std::string& column,
                         const std::vector<std::size_t>& rows) {
  return sample_stats(column_numbers(t, column, rows));
}

std::string stat_text(double v) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string mean_spread_text(const SampleStats& s) {
  if (s.count == 0) return "-";
  if (s.count == 1) return stat_text(s.mean);
  return stat_text(s.mean) + " ± " + stat_text(s.std);
}

namespace {

// the width a cell takes in a terminal: its UTF-8 characters
std::size_t text_width(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string markdown_table(const Table& t) {
  std::vector<std::size_t> width(t.header.size(), 3);
  const auto widen = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], text_width(cells[i]));
  };
  widen(t.header);
  for (const auto& row : t.rows) widen(row);
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string out = "|";
    for (std::size_t i = 0; i < width.size(); ++i) {
      const std::string cell = i < cells.size() ? cells[i] : "";
      out += " " + cell + std::string(width[i] - text_width(cell), ' ') + " |";
    }
    return out + "\n";
  };
  std::string out = line(t.header) + "|";
  for (std::size_t w : width) out += std::string(w + 2, '-') + "|";
  out += "\n";
  for (const auto& row : t.rows) out += line(row);
  return out;
}

void write_summary_md(const fs::path& dir, const std::string& title, const std::string& text,
                      const std::string& tables) {
  write_file_atomically((dir / kSummaryMd).string(),
                        "# " + title + "\n\n" + text + (text.empty() ? "" : "\n\n") + tables);
}

}  // namespace ppfc::app
