#include "common/csv.hpp"

#include <fstream>
#include <iterator>

#include "ppfc/error.hpp"

namespace ppfc::app {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' || c == '\r' ? ' ' : c;
  }
  return out + "\"";
}

std::string csv_row(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += csv_cell(cells[i]);
  }
  return out;
}

bool parse_csv_line(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cell += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return !quoted;
}

CsvTable read_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CsvTable t;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // no newline: half written
    std::vector<std::string> cells;
    const bool whole = parse_csv_line(text.substr(pos, end - pos), cells);
    if (t.header.empty()) {
      if (!whole) break;
      t.header = cells;
    } else {
      if (!whole || cells.size() != t.header.size()) break;
      t.rows.push_back(std::move(cells));
    }
    pos = end + 1;
    t.complete_bytes = pos;
  }
  if (t.header.empty()) throw Error(file.string() + ":1: expected a header line, found none");
  return t;
}

CsvTable drop_partial_row(const std::filesystem::path& file) {
  CsvTable t = read_csv(file);
  std::filesystem::resize_file(file, t.complete_bytes);
  return t;
}

}  // namespace ppfc::app
