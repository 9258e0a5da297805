#include "report/table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/atomic_write.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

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

std::string number_text(const char* format, double v) {
  if (!std::isfinite(v)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string stat_text(double v) { return number_text("%.4g", v); }

std::string short_text(double v) { return number_text("%.3g", v); }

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

std::string write_summary_md(const fs::path& dir, const std::string& title, const std::string& text,
                             const std::string& tables) {
  const std::string md = "# " + title + "\n\n" + text + (text.empty() ? "" : "\n\n") + tables;
  write_file_atomically((dir / kSummaryMd).string(), md);
  return md;
}

}  // namespace ppfc::app
