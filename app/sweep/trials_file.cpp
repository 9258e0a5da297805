#include "sweep/trials_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_write.hpp"
#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"
#include "report/table.hpp"

namespace ppfc::app {

namespace {

using nlohmann::json;

// JSON has no NaN: write null
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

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
    const bool whole = csv_cells(line, cells);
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
  const Table table{t.header, t.rows};
  int failures = 0;
  if (table.has("outcome")) {
    const std::size_t outcome = table.column("outcome");
    for (const auto& row : t.rows) failures += row[outcome] != "completed";
  }
  json metrics = json::object();
  for (const std::string& column : metric_columns()) {
    if (!table.has(column) || column == "outcome" || column == "scenario_hash") continue;
    const SampleStats s = column_stats(table, column);
    const auto value = [&](double v) { return s.count > 0 ? number_or_null(v) : json(nullptr); };
    const MetricFacts& facts = metric(column);
    metrics[column] = {{"label", facts.label}, {"unit", facts.unit},  {"count", s.count},
                       {"mean", value(s.mean)}, {"std", value(s.std)}, {"p5", value(s.p5)},
                       {"p50", value(s.p50)},   {"p95", value(s.p95)}, {"max", value(s.max)}};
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
