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
  TrialsFile t = read_csv(file);
  if (t.header.size() < 2 || t.header[0] != "trial" || t.header[1] != "seed") {
    throw Error(file.string() + ":1: expected a trials.csv header 'trial,seed,...'");
  }
  return t;
}

json summarize(const TrialsFile& t) {
  const Table table{t.header, t.rows};
  int failures = 0;
  if (table.has("outcome")) {
    const std::size_t outcome = table.column("outcome");
    for (const auto& row : t.rows) failures += row[outcome] != outcome_text(Outcome::completed);
  }
  json metrics = json::object();
  for (const std::string& column : metric_columns()) {
    if (!table.has(column) || column == "outcome" || column == "scenario_hash") continue;
    const SampleStats s = column_stats(table, column);
    const auto value = [&](double v) { return s.count > 0 ? number_or_null(v) : json(nullptr); };
    const MetricFacts& facts = metric(column);
    metrics[column] = {{"label", facts.label},  {"unit", facts.unit},  {"count", s.count},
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
