// The metric list (metrics/metric_list.hpp) and what is generated from it:
// a metric name misspelled in a study file (a sweep's limits, a tune's
// objective, limits and outcome, a baseline) stops the file's reading with
// file:line:column and key, never a silent 0; metrics.json and a study's CSV
// cells read back to the same metrics, refusing a missing, unknown or
// mistyped key; every outcome has one text and one parser.
//
// That a misspelled member or MetricId does not compile cannot be a test
// here; metrics/metric_list.hpp says how to see it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "check/baselines.hpp"
#include "metrics/metric_cells.hpp"
#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"
#include "scenario/sweep_spec.hpp"
#include "temp_files.hpp"
#include "tune/tune_spec.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// the error of reading `body` written to dir/name with `read`, the file's path cut off
template <typename Read>
std::string located_error(const std::string& name, const std::string& body, Read read) {
  const fs::path file = test::fresh_dir("metric_list", name) / (name + ".yaml");
  std::ofstream(file) << body;
  const std::string what = test::error_of([&] { read(file.string()); });
  EXPECT_EQ(what.rfind(file.string() + ":", 0), 0u) << what;
  return what.substr(std::min(what.size(), file.string().size() + 1));
}

TEST(MetricNames, AMisspelledLimitOfASweepStopsItsReadingAtTheLine) {
  const std::string body = "name: s\nbase: " + kShort +
                           "\nseed: 1\ntrials: 2\nparameters:\n"
                           "  layer_height.gain: {distribution: uniform, min: 4, max: 8}\n"
                           "limits:\n  nozzle_contacts: {max: 0}\n  tracking_rms: {max: 0.3}\n";
  EXPECT_EQ(located_error("sweep", body, load_sweep),
            "9:3: key 'limits.tracking_rms': expected a numeric metric of metrics.json, did you "
            "mean 'tracking_rms_mm'?");
}

// a tune file with this objective and these limits
std::string tune_body(const std::string& objective, const std::string& limits) {
  return "scenarios: [" + kShort +
         "]\nalgorithm: sbplx\nparameters:\n  layer_height.gain: {min: 1, max: 8}\n"
         "objective:\n" +
         objective + "limits:\n" + limits;
}

TEST(MetricNames, AMisspelledObjectiveLimitOrOutcomeOfATuneStopsItsReadingAtTheLine) {
  const std::string objective = "  tracking_rms_mm: {weight: 1, scale: 0.05}\n";
  const std::string limits = "  nozzle_contacts: {max: 0}\n";
  EXPECT_EQ(located_error("tune_objective",
                          tune_body("  layer_height_rms_mm: {weight: 1, scale: 0.05}\n", limits),
                          load_tune),
            "6:3: key 'objective.layer_height_rms_mm': expected a numeric metric of metrics.json, "
            "did you mean 'layer_height_rms_error_mm'?");
  EXPECT_EQ(
      located_error("tune_limit", tune_body(objective, "  nozle_contacts: {max: 0}\n"), load_tune),
      "8:3: key 'limits.nozle_contacts': expected a numeric metric of metrics.json, did you "
      "mean 'nozzle_contacts'?");
  EXPECT_EQ(
      located_error("tune_outcome", tune_body(objective, "  outcome: complete\n"), load_tune),
      "8:12: key 'limits.outcome': expected an outcome (completed, time_limit, diverged, "
      "approach_failed, lost_path, controller_stopped, nozzle_in_skin, gap_lost, not_printed), "
      "found \"complete\"");
}

TEST(MetricNames, AMisspelledBaselineStopsTheGatesFileAtTheLine) {
  const std::string body = "scenarios:\n  short:\n    file: " + kShort +
                           "\n    metrics:\n      path_coverage: {value: 1, tolerance: 0.01}\n"
                           "      angle_rms_dg: {value: 0.3, tolerance: 0.01}\n";
  EXPECT_EQ(
      located_error("baselines", body, read_baselines),
      "6:7: key 'scenarios.short.metrics.angle_rms_dg': not a numeric metric of metrics.json, "
      "did you mean 'angle_rms_deg'?");
}

// metrics with a distinct value in every member, a NaN and an odd outcome among them
RunMetrics distinct_metrics() {
  RunMetrics m;
  m.position_rms_mm = 0.1 / 3;
  m.tracking_max_mm = 1.0 / 7;
  m.bead_on_target = 0.875;
  m.true_angle_max_deg = std::numeric_limits<double>::quiet_NaN();
  m.solver_failures = 3;
  m.command_rate_limited_samples = 12345678901L;
  m.outcome = Outcome::lost_path;
  m.seed = 18446744073709551615ULL;
  m.scenario = "short";
  m.scenario_hash = "0123456789abcdef";
  return m;
}

TEST(MetricRecord, MetricsJsonReadsBackToTheSameMetrics) {
  const RunMetrics m = distinct_metrics();
  // through text, as metrics.json is written and read: NaN becomes null and back
  const nlohmann::json j = nlohmann::json::parse(to_json(m).dump(2));
  EXPECT_TRUE(j.at("true_angle_max_deg").is_null());
  EXPECT_EQ(j.at("outcome"), "lost_path");
  const RunMetrics back = metrics_from_json(j, "metrics.json");
  EXPECT_EQ(back.position_rms_mm, m.position_rms_mm);
  EXPECT_EQ(back.tracking_max_mm, m.tracking_max_mm);
  EXPECT_EQ(back.bead_on_target, 0.875);
  EXPECT_TRUE(std::isnan(back.true_angle_max_deg));
  EXPECT_EQ(back.solver_failures, 3);
  EXPECT_EQ(back.command_rate_limited_samples, 12345678901L);
  EXPECT_EQ(back.outcome, Outcome::lost_path);
  EXPECT_EQ(back.seed, m.seed);
  EXPECT_EQ(back.scenario_hash, m.scenario_hash);
  EXPECT_EQ(to_json(back).dump(), j.dump());
}

TEST(MetricRecord, AMissingUnknownOrMistypedKeyIsRefusedByName) {
  const nlohmann::json good = to_json(distinct_metrics());
  nlohmann::json missing = good;
  missing.erase("tracking_rms_mm");
  EXPECT_EQ(test::error_of([&] { metrics_from_json(missing, "run/metrics.json"); }),
            "run/metrics.json: key 'tracking_rms_mm': expected a value (every metric of "
            "`ppfc-sim metrics` is one), found no such key");
  nlohmann::json unknown = good;
  unknown["tracking_rms"] = 0.0;
  EXPECT_EQ(test::error_of([&] { metrics_from_json(unknown, "run/metrics.json"); }),
            "run/metrics.json: key 'tracking_rms': expected a metric of `ppfc-sim metrics` or "
            "outcome, seed, scenario, scenario_hash, found a key this ppfc-sim does not know");
  nlohmann::json text = good;
  text["nozzle_contacts"] = "none";
  EXPECT_EQ(test::error_of([&] { metrics_from_json(text, "m.json"); }),
            "m.json: key 'nozzle_contacts': expected an integer, found \"none\"");
  nlohmann::json outcome = good;
  outcome["outcome"] = "finished";
  EXPECT_NE(test::error_of([&] {
              metrics_from_json(outcome, "m.json");
            }).find("key 'outcome': expected one of completed, time_limit"),
            std::string::npos);
}

TEST(MetricCells, CellsReadBackToTheSameMetricsAndABadCellIsNamed) {
  const RunMetrics m = distinct_metrics();
  const std::vector<std::string> cells = metric_cells(m);
  ASSERT_EQ(cells.size(), metric_columns().size());
  // every metric has its column, beside outcome and scenario_hash, sorted as metrics.json
  EXPECT_EQ(metric_columns().size(), metric_facts().size() + 2);
  EXPECT_TRUE(std::is_sorted(metric_columns().begin(), metric_columns().end()));
  const auto cell = [&](const std::string& name) {
    const auto it = std::find(metric_columns().begin(), metric_columns().end(), name);
    return cells.at(static_cast<std::size_t>(it - metric_columns().begin()));
  };
  EXPECT_EQ(cell("position_rms_mm"), "0.033333333333333333");  // 17 significant digits
  EXPECT_EQ(cell("command_rate_limited_samples"), "12345678901");
  EXPECT_EQ(cell("outcome"), "lost_path");
  EXPECT_EQ(cell("true_angle_max_deg"), "nan");

  std::vector<std::string> row = {"label"};
  row.insert(row.end(), cells.begin(), cells.end());
  const RunMetrics back = metrics_from_cells(row, 1, "trials.csv:2");
  EXPECT_EQ(back.position_rms_mm, m.position_rms_mm);
  EXPECT_EQ(back.tracking_max_mm, m.tracking_max_mm);
  EXPECT_EQ(back.command_rate_limited_samples, m.command_rate_limited_samples);
  EXPECT_EQ(back.outcome, Outcome::lost_path);
  EXPECT_EQ(metric_cells(back), cells);

  const auto at = [&](const std::string& name) {
    return 1 + static_cast<std::size_t>(
                   std::find(metric_columns().begin(), metric_columns().end(), name) -
                   metric_columns().begin());
  };
  std::vector<std::string> bad = row;
  bad[at("nozzle_contacts")] = "0.5";
  EXPECT_EQ(test::error_of([&] { metrics_from_cells(bad, 1, "trials.csv:2"); }),
            "trials.csv:2: column 'nozzle_contacts': expected an integer, found '0.5'");
  bad = row;
  bad[at("tracking_rms_mm")] = "";
  EXPECT_EQ(test::error_of([&] { metrics_from_cells(bad, 1, "trials.csv:2"); }),
            "trials.csv:2: column 'tracking_rms_mm': expected a number, found ''");
}

TEST(MetricValue, EachIdReadsItsOwnMember) {
  RunMetrics m;
  m.angle_rms_deg = 0.25;
  m.nozzle_contacts = 2;
  m.bead_placement_max_mm = 1.5;  // a member of SkinMetrics
  EXPECT_EQ(metric_value(m, MetricId::angle_rms_deg), 0.25);
  EXPECT_EQ(metric_value(m, MetricId::nozzle_contacts), 2.0);
  EXPECT_EQ(metric_value(m, MetricId::bead_placement_max_mm), 1.5);
  EXPECT_EQ(metric_value(m, MetricId::tracking_rms_mm), 0.0);
  // the registry's entry of an id is the metric of that name
  for (const MetricFacts& f : metric_facts()) EXPECT_EQ(&metric(f.id), &metric(f.name)) << f.name;
  EXPECT_EQ(metric(MetricId::path_completion).name, "path_completion");
}

TEST(Outcome, EveryValueHasOneTextAndParsesBack) {
  for (const Outcome o :
       {Outcome::completed, Outcome::time_limit, Outcome::diverged, Outcome::approach_failed,
        Outcome::lost_path, Outcome::controller_stopped}) {
    EXPECT_EQ(parse_outcome(outcome_text(o)), o) << outcome_text(o);
    EXPECT_STRNE(outcome_meaning(o), "?");
  }
  EXPECT_STREQ(outcome_text(Outcome::approach_failed), "approach_failed");
  EXPECT_FALSE(parse_outcome("Completed").has_value());
  EXPECT_FALSE(parse_outcome("error: the scene did not load").has_value());
}

}  // namespace
}  // namespace ppfc::app
