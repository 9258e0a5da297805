#include "sweep/trials_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_write.hpp"
#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

using nlohmann::json;

bool parse_csv_line(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return !quoted;
}

double percentile(std::vector<double> sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double pos = p * (sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

// JSON has no NaN: write null
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

// one line of cells; false when the line ends inside quotes
TrialsFile read_trials(const std::filesystem::path& file) {
  TrialsFile t;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // no newline: half written
    const std::string line = text.substr(pos, end - pos);
    ++line_number;
    std::vector<std::string> cells;
    const bool whole = parse_csv_line(line, cells);
    if (line_number == 1) {
      if (!whole || cells.size() < 2 || cells[0] != "trial" || cells[1] != "seed") {
        throw Error(file.string() + ":1: expected a trials.csv header 'trial,seed,...'");
      }
      t.header = cells;
    } else {
      if (!whole || cells.size() != t.header.size()) break;
      t.rows.push_back(cells);
    }
    pos = end + 1;
    t.complete_bytes = pos;
  }
  return t;
}

std::vector<std::string> metric_cells(const RunMetrics& m) {
  const json j = to_json(m);
  std::vector<std::string> cells;
  for (const std::string& column : metric_columns()) cells.push_back(metric_text(j.at(column)));
  return cells;
}

std::vector<std::string> metric_columns() {
  std::vector<std::string> out;
  const json metrics = to_json(RunMetrics{});
  for (const auto& [key, value] : metrics.items()) {
    if (key == "seed" || key == "scenario") continue;  // trials.csv has them already
    out.push_back(key);
  }
  return out;
}

json summarize(const TrialsFile& t) {
  const auto column_index = [&](const std::string& name) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    return it == t.header.end() ? -1 : static_cast<int>(it - t.header.begin());
  };
  const int outcome = column_index("outcome");
  int failures = 0;
  for (const auto& row : t.rows) failures += outcome >= 0 && row[outcome] != "completed";
  json metrics = json::object();
  for (const std::string& column : metric_columns()) {
    const int c = column_index(column);
    if (c < 0 || column == "outcome" || column == "scenario_hash") continue;
    std::vector<double> v;
    for (const auto& row : t.rows) {
      char* end = nullptr;
      const double x = std::strtod(row[c].c_str(), &end);
      if (!row[c].empty() && end && *end == '\0' && std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    double mean = 0, var = 0;
    for (double x : v) mean += x;
    mean = v.empty() ? std::nan("") : mean / v.size();
    for (double x : v) var += (x - mean) * (x - mean);
    const MetricFacts& facts = metric(column);
    metrics[column] = {
        {"label", facts.label},
        {"unit", facts.unit},
        {"count", v.size()},
        {"mean", number_or_null(mean)},
        {"std", number_or_null(v.empty() ? std::nan("") : std::sqrt(var / v.size()))},
        {"p5", number_or_null(percentile(v, 0.05))},
        {"p50", number_or_null(percentile(v, 0.5))},
        {"p95", number_or_null(percentile(v, 0.95))},
        {"max", number_or_null(v.empty() ? std::nan("") : v.back())}};
  }
  return {{"trials", t.rows.size()},
          {"failures", failures},
          {"completed", static_cast<int>(t.rows.size()) - failures},
          {"metrics", metrics}};
}

void write_summary(const std::string& trials_csv, const std::string& summary_json) {
  write_file_atomically(summary_json, summarize(read_trials(trials_csv)).dump(2) + "\n");
}

}  // namespace ppfc::app
