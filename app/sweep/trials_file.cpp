#include "sweep/trials_file.hpp"

#include <cmath>

#include "metrics/metric_facts.hpp"
#include "ppfc/error.hpp"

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

json summarize(const StudyRows& trials) {
  const int failures = trials.failures();
  json metrics = json::object();
  for (const MetricFacts& facts : metric_facts()) {
    const SampleStats s = sample_stats(metric_values(trials.rows, facts.id));
    const auto value = [&](double v) { return s.count > 0 ? number_or_null(v) : json(nullptr); };
    metrics[facts.name] = {{"label", facts.label},  {"unit", facts.unit},  {"count", s.count},
                           {"mean", value(s.mean)}, {"std", value(s.std)}, {"p5", value(s.p5)},
                           {"p50", value(s.p50)},   {"p95", value(s.p95)}, {"max", value(s.max)}};
  }
  return {{"trials", trials.rows.size()},
          {"failures", failures},
          {"completed", static_cast<int>(trials.rows.size()) - failures},
          {"metrics", metrics}};
}

}  // namespace ppfc::app
