#include "toolpath/outline_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "yaml/error.hpp"

namespace ppfc::app {
namespace {

constexpr std::size_t kMaxCorners = 1'000'000;

struct Cell {
  std::string text;
  int column = 1;  // 1-based, where the cell starts
};

std::vector<Cell> split_cells(const std::string& line) {
  std::vector<Cell> cells(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == ',') {
      cells.push_back({"", static_cast<int>(i) + 2});
    } else {
      cells.back().text += line[i];
    }
  }
  // spaces around a cell are not part of it
  for (Cell& c : cells) {
    const std::size_t first = c.text.find_first_not_of(" \t\r");
    const std::size_t last = c.text.find_last_not_of(" \t\r");
    c.column += first == std::string::npos ? 0 : static_cast<int>(first);
    c.text = first == std::string::npos ? "" : c.text.substr(first, last - first + 1);
  }
  return cells;
}

std::string shown(const std::string& text) {
  return text.empty() ? "an empty cell" : "'" + text + "'";
}

double number(const Cell& c, const SourceMark& at, const char* what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(c.text.c_str(), &end);
  if (c.text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw ScenarioError(
        at, "", std::string("expected ") + what + " (a finite number), found " + shown(c.text));
  }
  return v;
}

struct Reader {
  std::string file;
  bool with_loop = false;
  std::vector<std::vector<Eigen::Vector2d>> loops;
  std::vector<int> first_line;  // of each loop

  void header(const std::vector<Cell>& cells, int line) {
    std::vector<std::string> names;
    for (const Cell& c : cells) names.push_back(c.text);
    with_loop = names == std::vector<std::string>{"loop", "x_mm", "y_mm"};
    if (!with_loop && names != std::vector<std::string>{"x_mm", "y_mm"}) {
      std::string found;
      for (std::size_t i = 0; i < names.size(); ++i) found += (i ? "," : "") + names[i];
      throw ScenarioError(
          {file, line, 1}, "",
          "expected the header 'x_mm,y_mm' or 'loop,x_mm,y_mm', found '" + found + "'");
    }
  }

  void row(const std::vector<Cell>& cells, int line) {
    const std::size_t want = with_loop ? 3 : 2;
    if (cells.size() != want) {
      const int col = static_cast<int>(cells.size() > want ? cells[want].column : 1);
      throw ScenarioError(
          {file, line, col}, "",
          "expected " + std::to_string(want) + " cells, found " + std::to_string(cells.size()));
    }
    std::size_t loop = 0;
    if (with_loop) {
      const double v = number(cells[0], {file, line, cells[0].column}, "a loop number");
      const std::size_t next = loops.size();
      if (v != std::floor(v) || v < 0.0 || (v != next && v != next - 1.0) ||
          (next == 0 && v != 0.0)) {
        throw ScenarioError({file, line, cells[0].column}, "",
                            "expected loop " + std::to_string(next == 0 ? 0 : next - 1) +
                                (next == 0 ? "" : " or " + std::to_string(next)) + ", found " +
                                shown(cells[0].text));
      }
      loop = static_cast<std::size_t>(v);
    }
    const Cell& cx = cells[want - 2];
    const Cell& cy = cells[want - 1];
    const Eigen::Vector2d p(number(cx, {file, line, cx.column}, "x_mm"),
                            number(cy, {file, line, cy.column}, "y_mm"));
    if (loop == loops.size()) {
      loops.emplace_back();
      first_line.push_back(line);
    }
    loops[loop].push_back(1e-3 * p);
  }
};

// the loop's corners, the repeated first corner dropped
Polyline2 corners(std::vector<Eigen::Vector2d> points, const SourceMark& at) {
  if (points.size() > 1 && points.front() == points.back()) points.pop_back();
  if (points.size() < 3) {
    throw ScenarioError(
        at, "", "expected a loop of at least 3 corners, found " + std::to_string(points.size()));
  }
  Polyline2 out(2, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points[i];
  return out;
}

}  // namespace

PrintRegion read_outline_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot read the outline file");
  Reader r;
  r.file = file.string();
  std::string text;
  bool have_header = false;
  std::size_t count = 0;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    if (!have_header) {
      r.header(split_cells(text), line);
      have_header = true;
    } else {
      if (++count > kMaxCorners) {
        throw ScenarioError({r.file, line, 1}, "",
                            "expected at most " + std::to_string(kMaxCorners) + " corners");
      }
      r.row(split_cells(text), line);
    }
  }
  if (!have_header)
    throw ScenarioError({r.file, 1, 1}, "", "expected a header, found an empty file");
  if (r.loops.empty()) throw ScenarioError({r.file, 2, 1}, "", "expected corners, found none");
  Polygons loops;
  for (std::size_t l = 0; l < r.loops.size(); ++l) {
    loops.push_back(corners(r.loops[l], {r.file, r.first_line[l], 1}));
  }
  return make_region(loops, r.file);
}

}  // namespace ppfc::app
