#include "metrics/metric_cells.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <map>
#include <sstream>

#include "metrics/metric_fields.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

// seed and scenario are a study's labels, not its metric columns
bool is_column(const std::string& name) { return name != "seed" && name != "scenario"; }

std::string cell_of(double v) { return metric_cell(v); }
std::string cell_of(long long v) { return std::to_string(v); }
std::string cell_of(const std::string& v) { return v; }
std::string cell_of(Outcome o) { return outcome_text(o); }

// one cell read into its member, refusing a cell of another kind
class CellReader {
 public:
  CellReader(const std::map<std::string, const std::string*>& cells, const std::string& where)
      : cells_(cells), where_(where) {}

  void operator()(const char* name, double& v) const {
    const std::string* c = cell(name);
    if (!c) return;
    char* end = nullptr;
    v = std::strtod(c->c_str(), &end);
    if (c->empty() || *end != '\0') fail(name, "a number", *c);
  }
  void operator()(const char* name, int& v) const {
    v = static_cast<int>(integer(name, INT_MIN, INT_MAX));
  }
  void operator()(const char* name, long& v) const { v = integer(name, LONG_MIN, LONG_MAX); }
  void operator()(const char*, std::uint64_t&) const {}  // seed: a label
  void operator()(const char* name, std::string& v) const {
    if (const std::string* c = cell(name)) v = *c;
  }
  void operator()(const char* name, Outcome& v) const {
    const std::string* c = cell(name);
    if (!c) return;
    const std::optional<Outcome> o = parse_outcome(*c);
    if (!o) fail(name, "an outcome (" + outcome_names() + ")", *c);
    v = *o;
  }

 private:
  const std::string* cell(const char* name) const {
    const auto it = cells_.find(name);
    return it == cells_.end() ? nullptr : it->second;
  }
  long integer(const char* name, long lo, long hi) const {
    const std::string* c = cell(name);
    if (!c) return 0;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(c->c_str(), &end, 10);
    if (c->empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
      fail(name, "an integer", *c);
    }
    return v;
  }
  [[noreturn]] void fail(const char* name, const std::string& expected,
                         const std::string& found) const {
    throw Error(where_ + ": column '" + name + "': expected " + expected + ", found '" + found +
                "'");
  }

  const std::map<std::string, const std::string*>& cells_;
  const std::string& where_;
};

}  // namespace

std::string metric_cell(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

const std::vector<std::string>& metric_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> out;
    const RunMetrics m;
    visit_fields(m, [&](const char* name, const auto&) {
      if (is_column(name)) out.push_back(name);
    });
    std::sort(out.begin(), out.end());
    return out;
  }();
  return columns;
}

std::vector<std::string> metric_cells(const RunMetrics& m) {
  std::map<std::string, std::string> by_name;
  visit_fields(m, [&](const char* name, const auto& v) {
    if (!is_column(name)) return;
    if constexpr (std::is_integral_v<std::decay_t<decltype(v)>>) {
      by_name[name] = cell_of(static_cast<long long>(v));
    } else {
      by_name[name] = cell_of(v);
    }
  });
  std::vector<std::string> cells;
  for (const std::string& c : metric_columns()) cells.push_back(by_name.at(c));
  return cells;
}

RunMetrics metrics_from_cells(const std::vector<std::string>& cells, std::size_t first,
                              const std::string& where) {
  const std::vector<std::string>& columns = metric_columns();
  if (cells.size() < first + columns.size()) {
    throw Error(where + ": expected " + std::to_string(first + columns.size()) + " cells, found " +
                std::to_string(cells.size()));
  }
  std::map<std::string, const std::string*> by_name;
  for (std::size_t k = 0; k < columns.size(); ++k) by_name[columns[k]] = &cells[first + k];
  RunMetrics m;
  visit_fields(m, CellReader(by_name, where));
  return m;
}

}  // namespace ppfc::app
