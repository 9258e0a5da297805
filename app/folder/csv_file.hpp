#pragma once

// The run folder's one CSV dialect: common/csv.hpp's (cells joined by
// commas, a cell quoted only where it holds a comma, a quote or a line
// break, one row a line, a header first), every number as the shortest text
// that reads back as the same double (std::to_chars; NaN is "nan"). CsvLine
// writes a line into a fixed buffer, so that a row written from the control
// loop allocates nothing; CsvFile reads a file back with located errors.

#include <array>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace ppfc::app {

class CsvLine {
 public:
  CsvLine& number(double v);
  CsvLine& integer(long long v);
  CsvLine& text(std::string_view s);  // quoted where it needs it
  CsvLine& texts(const std::vector<std::string>& cells);
  // the line and its newline onto out; the next cell starts a new line
  void write(std::ostream& out);
  void append_to(std::string& out);

 private:
  void separate();
  static constexpr std::size_t kCapacity = 8192;
  std::array<char, kCapacity> buffer_{};
  std::size_t size_ = 0;
  bool first_ = true;
};

// a CSV file in that dialect read back: its header and its rows' cells. A
// last line without its newline (a process that died while writing it) is
// left out. Throws ppfc::Error naming the file (and the line) when the file
// cannot be read, has no header, or a row has another cell count than the
// header.
class CsvFile {
 public:
  explicit CsvFile(const std::filesystem::path& file);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  bool has(std::string_view column) const;
  // the column's index; throws "FILE:1: expected a column 'name', found the header ..."
  int column(std::string_view name) const;
  // a cell as a number ("nan" and an empty cell: NaN); throws naming the
  // line, the column and what it found
  double number(std::size_t row, int column) const;
  const std::string& text(std::size_t row, int column) const { return rows_[row][column]; }
  // "FILE:LINE" of a row, for messages
  std::string where(std::size_t row) const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace ppfc::app
