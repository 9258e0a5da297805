// The metric registry (metrics/metric_facts.hpp): `ppfc-sim metrics --json`
// is JSON with every field of every entry, its entries are exactly the
// numeric metrics of a real run's metrics.json, the Markdown tables are made
// of it, and a sweep's summary names each metric's label and unit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "metrics/metric_facts.hpp"
#include "metrics/metric_tables.hpp"
#include "ppfc_sim.hpp"
#include "sweep/trials_file.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// the unit a metric's name spells (its suffix), or "1" / "count" for a bare
// ratio or count, which the name cannot tell apart
std::string unit_of_name(const std::string& name) {
  const auto ends = [&name](const std::string& suffix) {
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_mm_s")) return "mm/s";
  if (ends("_mm2")) return "mm^2";
  if (ends("_mm3")) return "mm^3";
  for (const char* unit : {"mm", "deg", "ms", "us", "s"}) {
    if (ends(std::string("_") + unit)) return unit;
  }
  const std::set<std::string> counts = {"solver_failures",
                                        "qp_limit_steps",
                                        "solve_overruns",
                                        "solves_not_converged",
                                        "printed_points",
                                        "icp_iterations",
                                        "joint_limit_violations",
                                        "velocity_limit_violations",
                                        "acceleration_limit_exceedances",
                                        "command_rate_limited_samples",
                                        "nozzle_contacts",
                                        "torque_clipping_steps",
                                        "sensor_nan_readings",
                                        "sensor_invalid_readings",
                                        "pieces",
                                        "layers_printed"};
  return counts.count(name) ? "count" : "1";
}

std::set<std::string> registry_names() {
  std::set<std::string> names;
  for (const MetricFacts& m : metric_facts()) names.insert(m.name);
  return names;
}

TEST(MetricRegistry, JsonOfTheCommandHasEveryFieldOfEveryEntry) {
  const fs::path dir = test::fresh_dir("metric_registry", "json");
  const test::Outcome o = test::ppfc_sim(dir, "metrics --json");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json j = json::parse(o.out);  // throws (and fails) on anything but JSON
  const json& list = j.at("metrics");
  ASSERT_EQ(list.size(), metric_facts().size());
  std::set<std::string> names;
  for (const json& m : list) {
    const std::string name = m.at("name").get<std::string>();
    names.insert(name);
    const MetricFacts& facts = metric(name);
    EXPECT_EQ(m.at("unit").get<std::string>(), facts.unit) << name;
    EXPECT_EQ(facts.unit, unit_of_name(name)) << name;
    EXPECT_EQ(m.at("better").get<std::string>(), better_text(facts.better)) << name;
    EXPECT_EQ(m.at("machine_dependent").get<bool>(), facts.machine_dependent) << name;
    EXPECT_EQ(m.at("gate").at("relative").get<double>(), facts.gate.relative) << name;
    EXPECT_EQ(m.at("gate").at("floor").get<double>(), facts.gate.floor) << name;
    EXPECT_FALSE(m.at("label").get<std::string>().empty()) << name;
    EXPECT_FALSE(m.at("description").get<std::string>().empty()) << name;
  }
  EXPECT_EQ(names, registry_names());  // no name twice
  // the facts the tools act on
  EXPECT_TRUE(metric("solve_time_p99_ms").machine_dependent);
  EXPECT_FALSE(metric("tracking_rms_mm").machine_dependent);
  EXPECT_EQ(metric("path_completion").better, Better::higher);
  EXPECT_EQ(metric("speed_along_path_p50_mm_s").better, Better::neither);
  EXPECT_THROW(metric("no_such_metric"), Error);
}

TEST(MetricRegistry, EveryNumericKeyOfARealRunIsAnEntryAndEveryEntryIsAKey) {
  const fs::path dir = test::fresh_dir("metric_registry", "run");
  const test::Outcome o =
      test::ppfc_sim(dir, "run '" + kShort + "' --out '" + (dir / "run").string() + "' --quiet");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json metrics = json::parse(test::read_text(dir / "run" / "metrics.json"));
  // a metric that does not apply to this print is null: a print of one
  // pattern has no region (metrics/print_region.hpp)
  std::set<std::string> numeric, none;
  for (const auto& [key, value] : metrics.items()) {
    if (value.is_number() && key != "seed") numeric.insert(key);
    if (value.is_null()) none.insert(key);
  }
  const std::set<std::string> region_only = {
      "region_coverage", "overfill_fraction",      "region_coverage_floor",
      "overfill_floor",  "line_spacing_mean_mm",   "line_spacing_rms_error_mm",
      "region_area_mm2", "region_perimeter_mm",    "region_edge_rms_mm",
      "wound_coverage",  "wound_overfill_fraction"};
  EXPECT_EQ(none, region_only);
  numeric.insert(none.begin(), none.end());
  EXPECT_EQ(numeric, registry_names());
  // a count is a whole number in the file
  for (const MetricFacts& m : metric_facts()) {
    if (m.unit != "count") continue;
    const double v = metrics.at(m.name).get<double>();
    EXPECT_EQ(v, std::round(v)) << m.name;
  }
  // the run printed its path (measured 0.9965 of it)
  EXPECT_EQ(metrics.at("outcome").get<std::string>(), "completed");
  EXPECT_GT(metrics.at("path_completion").get<double>(), 0.99);
}

TEST(MetricRegistry, MarkdownTablesAreMadeOfTheEntries) {
  const fs::path dir = test::fresh_dir("metric_registry", "markdown");
  const test::Outcome readme = test::ppfc_sim(dir, "metrics --markdown");
  ASSERT_EQ(readme.exit_code, 0) << readme.err;
  EXPECT_EQ(readme.out, metrics_readme_markdown());
  EXPECT_EQ(readme.out.rfind("| metric | unit | what it measures |\n|---|---|---|\n", 0), 0u);
  // a family is one row, its names joined where they differ
  EXPECT_NE(readme.out.find("| `position_{rms,std,max}_mm` | mm | Table II's measure"),
            std::string::npos)
      << readme.out;
  EXPECT_NE(readme.out.find("| `layer_height_{rms,p95,max}_error_mm` | mm |"), std::string::npos);
  EXPECT_NE(readme.out.find("| `speed_along_path_{p5,p50,p95,max,min}_mm_s` | mm/s |"),
            std::string::npos);
  EXPECT_NE(readme.out.find("| `backtrack_mm` | mm |"), std::string::npos);

  const test::Outcome full = test::ppfc_sim(dir, "metrics --markdown --full");
  ASSERT_EQ(full.exit_code, 0) << full.err;
  EXPECT_EQ(full.out, metrics_full_markdown());
  EXPECT_EQ(static_cast<std::size_t>(std::count(full.out.begin(), full.out.end(), '\n')),
            metric_facts().size() + 2);  // the header, its rule and a row per metric
  EXPECT_NE(full.out.find("| `tracking_rms_mm` | tracking rms | mm | lower | 5 %, at least "
                          "0.0001 | printed tool positions against the achievable path"),
            std::string::npos)
      << full.out;
  EXPECT_NE(full.out.find("| `path_completion` | path completion | 1 | higher | 0.005 |"),
            std::string::npos);
  EXPECT_NE(full.out.find("| `nozzle_contacts` | nozzle contacts | count | lower | exact |"),
            std::string::npos);
  EXPECT_NE(full.out.find("| `timing_step_us` | control step | us | lower | not compared"),
            std::string::npos);
  // --json and --markdown together are refused
  EXPECT_NE(test::ppfc_sim(dir, "metrics --json --markdown").exit_code, 0);
}

TEST(MetricRegistry, SweepSummaryGivesEachMetricItsLabelAndUnit) {
  StudyRows t{{"trial", "seed"}, {}};
  for (const auto& [tracking, completion, outcome] :
       {std::tuple{0.25, 1.0, Outcome::completed}, std::tuple{0.75, 0.5, Outcome::lost_path}}) {
    RunMetrics m;
    m.tracking_rms_mm = tracking;
    m.path_completion = completion;
    m.outcome = outcome;
    t.rows.push_back({{std::to_string(t.rows.size()), "1"}, m, "", "", 0});
  }
  const json summary = summarize(t);
  EXPECT_EQ(summary.at("failures").get<int>(), 1);
  const json& tracking = summary.at("metrics").at("tracking_rms_mm");
  EXPECT_EQ(tracking.at("label").get<std::string>(), "tracking rms");
  EXPECT_EQ(tracking.at("unit").get<std::string>(), "mm");
  EXPECT_EQ(tracking.at("mean").get<double>(), 0.5);
  EXPECT_EQ(tracking.at("max").get<double>(), 0.75);
  EXPECT_EQ(summary.at("metrics").at("path_completion").at("unit").get<std::string>(), "1");
}

}  // namespace
}  // namespace ppfc::app
