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

TrialsFile read_trials(const std::filesystem::path& file) {
  TrialsFile t = read_csv(file);
  if (t.header.size() < 2 || t.header[0] != "trial" || t.header[1] != "seed") {
    throw Error(file.string() + ":1: expected a trials.csv header 'trial,seed,...'");
  }
  return t;
}

bool is_timing_column(const std::string& c) { return depends_on_machine(c); }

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
    metrics[column] = {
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
