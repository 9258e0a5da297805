#include "folder/csv_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <ostream>

#include "common/csv.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// the widest cell a number can take (std::to_chars' longest double, with room)
constexpr std::size_t kNumberWidth = 32;

std::string joined(const std::vector<std::string>& cells) {
  std::string out;
  for (const std::string& c : cells) out += (out.empty() ? "" : ",") + c;
  return out;
}

}  // namespace

void CsvLine::separate() {
  if (!first_) buffer_[size_++] = ',';
  first_ = false;
}

CsvLine& CsvLine::number(double v) {
  if (size_ + kNumberWidth > kCapacity) throw Error("CSV line: longer than 8 kB");
  separate();
  char* const begin = buffer_.data() + size_;
  if (std::isnan(v)) {
    // one spelling for every NaN, whatever its sign bit
    for (char c : {'n', 'a', 'n'}) buffer_[size_++] = c;
    return *this;
  }
  size_ += std::to_chars(begin, buffer_.data() + kCapacity, v).ptr - begin;
  return *this;
}

CsvLine& CsvLine::integer(long long v) {
  if (size_ + kNumberWidth > kCapacity) throw Error("CSV line: longer than 8 kB");
  separate();
  char* const begin = buffer_.data() + size_;
  size_ += std::to_chars(begin, buffer_.data() + kCapacity, v).ptr - begin;
  return *this;
}

CsvLine& CsvLine::text(std::string_view s) {
  const bool plain = s.find_first_of(",\"\n\r") == std::string_view::npos;
  const std::string quoted = plain ? std::string() : csv_cell(std::string(s));
  const std::string_view cell = plain ? s : std::string_view(quoted);
  if (size_ + cell.size() + 1 > kCapacity) throw Error("CSV line: longer than 8 kB");
  separate();
  for (char c : cell) buffer_[size_++] = c;
  return *this;
}

CsvLine& CsvLine::texts(const std::vector<std::string>& cells) {
  for (const std::string& c : cells) text(c);
  return *this;
}

void CsvLine::write(std::ostream& out) {
  buffer_[size_++] = '\n';
  out.write(buffer_.data(), static_cast<std::streamsize>(size_));
  size_ = 0;
  first_ = true;
}

void CsvLine::append_to(std::string& out) {
  buffer_[size_++] = '\n';
  out.append(buffer_.data(), size_);
  size_ = 0;
  first_ = true;
}

CsvFile::CsvFile(const std::filesystem::path& file) : name_(file.string()) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + name_);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> cells;
  for (std::size_t pos = 0, line = 1; pos < text.size(); ++line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // no newline: the row was cut short
    const bool whole = parse_csv_line(text.substr(pos, end - pos), cells);
    pos = end + 1;
    if (!whole) throw Error(name_ + ":" + std::to_string(line) + ": a quote is not closed");
    if (header_.empty()) {
      header_ = cells;
    } else if (cells.size() != header_.size()) {
      throw Error(name_ + ":" + std::to_string(line) + ": expected " +
                  std::to_string(header_.size()) + " cells, found " + std::to_string(cells.size()));
    } else {
      rows_.push_back(cells);
    }
  }
  if (header_.empty()) throw Error(name_ + ":1: expected a header line, found none");
}

bool CsvFile::has(std::string_view column) const {
  for (const std::string& h : header_) {
    if (h == column) return true;
  }
  return false;
}

int CsvFile::column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  throw Error(name_ + ":1: expected a column '" + std::string(name) + "', found the header '" +
              joined(header_) + "'");
}

double CsvFile::number(std::size_t row, int column) const {
  const std::string& cell = rows_[row][column];
  if (cell.empty() || cell == "nan" || cell == "-nan") return std::nan("");
  double v = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (error != std::errc() || end != cell.data() + cell.size()) {
    throw Error(where(row) + ": column '" + header_[column] + "': expected a number, found '" +
                cell + "'");
  }
  return v;
}

std::string CsvFile::where(std::size_t row) const { return name_ + ":" + std::to_string(row + 2); }

}  // namespace ppfc::app
