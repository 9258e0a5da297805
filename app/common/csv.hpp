#pragma once

// CSV files as the testbed writes them (trials.csv, compare.csv, budget.csv,
// history.csv): cells joined by commas, a cell with a comma, quote or line
// break quoted (quotes doubled, line breaks made spaces), one row a line, a
// header first. Rows are appended as they finish, so a file a process left
// behind may end in a half-written row: the reader leaves it out, and
// drop_partial_row cuts it off before a resumed study appends to the file.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ppfc::app {

// one cell as written: quoted (quotes doubled, line breaks made spaces)
// where it holds a comma, a quote or a line break, else as it is
std::string csv_cell(const std::string& text);

// one CSV line (no newline), cells quoted where they need it
std::string csv_row(const std::vector<std::string>& cells);

// the cells of one line; false when the line ends inside quotes
bool parse_csv_line(const std::string& line, std::vector<std::string>& cells);

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::uintmax_t complete_bytes = 0;  // up to the end of the last complete row
};

// the header and the complete rows of a CSV file: reading stops at a line
// without its newline, one that ends inside quotes or one whose cell count is
// not the header's (a process that died while writing it). Throws
// ppfc::Error when the file cannot be read or has no header line.
CsvTable read_csv(const std::filesystem::path& file);

// read_csv, then the file cut to its complete rows, so that rows appended
// next start on a line of their own
CsvTable drop_partial_row(const std::filesystem::path& file);

}  // namespace ppfc::app
