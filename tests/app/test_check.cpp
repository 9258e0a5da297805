// The regression gate: main passes against its baselines, a deliberately
// worsened controller (a tenth of k_d) fails it, a 20 % change of a PPFC+
// metric fails it on exactly that metric, the outputs CI reads (the table,
// JUnit XML) say which metric moved, and bad input (a baselines file, --set,
// --only) is refused before anything runs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "check/baselines.hpp"
#include "check/check.hpp"
#include "metrics/metric_facts.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"
#include "yaml/values.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const fs::path kRegression = fs::path(PPFC_SOURCE_DIR) / "scenarios" / "regression";
const std::string kBaselines = (kRegression / "baselines.yaml").string();

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("check", name); }

// the shipped baselines in dir, their relative files made absolute
fs::path copy_baselines(const fs::path& dir) {
  std::string text = test::read_text(kBaselines);
  const std::string base = kRegression.string() + "/";
  text = std::regex_replace(text, std::regex("file: "), "file: " + base);
  // every overlay of a list, each a path relative to the baselines' folder
  std::string out;
  const std::regex list("overlays: \\[([^\\]]*)\\]");
  auto from = text.cbegin();
  for (std::smatch m; std::regex_search(from, text.cend(), m, list); from = m.suffix().first) {
    out.append(m.prefix().first, m.prefix().second);
    out +=
        "overlays: [" + base + std::regex_replace(m[1].str(), std::regex(", "), ", " + base) + "]";
  }
  text = out.append(from, text.cend());
  const fs::path file = dir / "baselines.yaml";
  std::ofstream(file) << text;
  return file;
}

// the file with entry's baseline of metric multiplied by factor
void scale_baseline(const fs::path& file, const std::string& entry, const std::string& metric,
                    double factor) {
  double value = std::nan("");
  for (const BaselineEntry& e : read_baselines(file.string())) {
    for (const BaselineMetric& m : e.metrics) {
      if (e.name == entry && app::metric(m.metric).name == metric) value = m.value;
    }
  }
  ASSERT_TRUE(std::isfinite(value)) << entry << "." << metric;
  std::string text = test::read_text(file);
  const std::size_t at = text.find("\n      " + metric + ": ", text.find("\n  " + entry + ":\n"));
  const std::size_t begin = text.find("value: ", at) + 7;
  text.replace(begin, text.find(',', begin) - begin, detail::format_number(value * factor));
  std::ofstream(file) << text;
}

std::vector<CheckRow> failed_rows(const CheckResult& r) {
  std::vector<CheckRow> out;
  for (const CheckRow& row : r.rows) {
    if (!row.pass) out.push_back(row);
  }
  return out;
}

TEST(RegressionGate, PassesOnMainAndFailsWithATenthOfKd) {
  const CheckResult main_result = run_check(kBaselines);
  EXPECT_TRUE(main_result.passed) << check_table(main_result);
  // a row for each entry's outcome and each of its metrics in the file, none skipped
  std::size_t rows = 0;
  for (const BaselineEntry& e : read_baselines(kBaselines)) rows += 1 + e.metrics.size();
  EXPECT_EQ(main_result.rows.size(), rows);

  CheckOptions worse_options;
  worse_options.sets = {"controller.k_d=8000"};
  const CheckResult worse = run_check(kBaselines, worse_options);
  EXPECT_FALSE(worse.passed) << check_table(worse);
  int worse_tracking = 0;
  for (const CheckRow& r : worse.rows) {
    if (!r.pass && r.verdict == "WORSE" &&
        (r.metric == "tracking_rms_mm" || r.metric == "position_rms_mm")) {
      ++worse_tracking;
      EXPECT_GT(r.now, r.baseline + r.tolerance);
    }
  }
  EXPECT_GE(worse_tracking, 2) << check_table(worse);
  const std::string table = check_table(worse);
  EXPECT_NE(table.find("REGRESSION"), std::string::npos);

  const fs::path xml = fresh_dir("junit") / "regression.xml";
  write_junit(worse, xml.string());
  const std::string text = test::read_text(xml);
  EXPECT_NE(text.find("<testsuite name=\"ppfc-sim check\""), std::string::npos);
  EXPECT_NE(text.find("<failure message=\"WORSE\">tracking_rms_mm"), std::string::npos) << text;
}

// every shipped tolerance lets no 20 % change of its value through
TEST(RegressionGate, NoShippedToleranceHidesATwentyPercentChange) {
  int checked = 0;
  for (const BaselineEntry& e : read_baselines(kBaselines)) {
    for (const BaselineMetric& m : e.metrics) {
      if (m.value == 0) continue;
      EXPECT_LT(m.tolerance, 0.2 * std::abs(m.value)) << e.name << "." << metric(m.metric).name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// every shipped tolerance is its metric's rule in the registry, max(floor,
// relative |value|) (scripts/rebaseline.sh writes them so): none loosened or
// tightened by hand without the registry saying so
TEST(RegressionGate, EveryShippedToleranceIsItsMetricsRule) {
  int checked = 0;
  for (const BaselineEntry& e : read_baselines(kBaselines)) {
    for (const BaselineMetric& m : e.metrics) {
      const GateTolerance& rule = metric(m.metric).gate;
      const double expected = std::max(rule.floor, rule.relative * std::abs(m.value));
      EXPECT_NEAR(m.tolerance, expected, 1e-15 * std::max(1.0, expected))
          << e.name << "." << metric(m.metric).name << ": the rule gives " << expected;
      ++checked;
    }
  }
  RecordProperty("tolerances_checked", checked);
}

// PPFC+ on the raster, the shortest PPFC+ entry: its baselines file passes,
// and a baseline of tracking rms or layer-height rms 20 % off fails on
// exactly that metric
TEST(RegressionGate, ATwentyPercentChangeOfAPlusMetricFailsOnThatMetric) {
  const fs::path dir = fresh_dir("twenty_percent");
  CheckOptions only;
  only.only = {"plus_raster"};
  const CheckResult unedited = run_check(copy_baselines(dir).string(), only);
  EXPECT_TRUE(unedited.passed) << check_table(unedited);
  EXPECT_EQ(unedited.rows.size(), 29u) << check_table(unedited);  // the outcome and 28 metrics
  for (const std::string metric : {"tracking_rms_mm", "layer_height_rms_error_mm"}) {
    for (const double factor : {1.2, 0.8}) {
      const fs::path file = copy_baselines(dir);
      scale_baseline(file, "plus_raster", metric, factor);
      const CheckResult r = run_check(file.string(), only);
      const std::vector<CheckRow> failed = failed_rows(r);
      ASSERT_EQ(failed.size(), 1u) << metric << " x " << factor << "\n" << check_table(r);
      EXPECT_EQ(failed[0].scenario, "plus_raster");
      EXPECT_EQ(failed[0].metric, metric);
      // a baseline above what the run measures: the run is better than it says
      EXPECT_EQ(failed[0].verdict, factor > 1 ? "CHANGED (better)" : "WORSE");
      EXPECT_LT(failed[0].tolerance, 0.06 * failed[0].now);  // 5 % of the value, no floor
      EXPECT_NE(check_table(r).find("REGRESSION: 29 checks, 1 failed"), std::string::npos)
          << check_table(r);
    }
  }
}

TEST(RegressionGate, ABadSetOrOnlyIsRefusedBeforeAnyRun) {
  int runs = 0;
  CheckOptions o;
  o.on_scenario = [&](const std::string&) { ++runs; };
  o.sets = {"nonexistent.key=1"};
  EXPECT_EQ(test::error_of([&] { run_check(kBaselines, o); }),
            "--set: key 'nonexistent.key': unknown key, expected one of name, seed, robot, skin, "
            "calibration, scan, patient, path, controller, clik, layer_height, rangefinder, sim, "
            "robot_error, encoder, elasticity, extruder, layers");
  o.sets = {"controller.kd=1"};
  EXPECT_EQ(test::error_of([&] { run_check(kBaselines, o); }),
            "--set: key 'controller.kd': unknown key, did you mean 'controller.k_d'?");
  o.sets = {};
  o.only = {"plus_rastr"};
  EXPECT_EQ(test::error_of([&] { run_check(kBaselines, o); }),
            "--only: key 'plus_rastr': expected the name of a scenario of " + kBaselines +
                ", found none of that name, did you mean 'plus_raster'?");
  EXPECT_EQ(runs, 0);
}

// each malformed baselines file gives one located message
std::string baselines_error(const fs::path& dir, const std::string& body) {
  const fs::path file = dir / "baselines.yaml";
  std::ofstream(file) << "scenarios:\n  plus:\n    file: " << kRegression.string()
                      << "/raster.yaml\n"
                      << body;
  const std::string what = test::error_of([&] { read_baselines(file.string()); });
  const std::string prefix = file.string() + ":";
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

TEST(RegressionGate, MalformedBaselinesNameTheLine) {
  const fs::path dir = fresh_dir("malformed");
  const std::string metrics = "    metrics:\n      tracking_rms_mm: {value: 1, tolerance: 0.1}\n";
  EXPECT_EQ(baselines_error(dir, "    metrics:\n      tracking_rms: {value: 1, tolerance: 0.1}\n"),
            "5:7: key 'scenarios.plus.metrics.tracking_rms': not a numeric metric of "
            "metrics.json, did you mean 'tracking_rms_mm'?");
  EXPECT_EQ(baselines_error(dir, "    metrcs:\n      tracking_rms_mm: {value: 1, tolerance: 0}\n"),
            "4:5: key 'scenarios.plus.metrcs': unknown key, did you mean 'metrics'?");
  EXPECT_EQ(baselines_error(dir, "    metrics:\n      tracking_rms_mm: {value: 1, tolernce: 0}\n"),
            "5:35: key 'scenarios.plus.metrics.tracking_rms_mm.tolernce': unknown key, did you "
            "mean 'tolerance'?");
  EXPECT_EQ(
      baselines_error(dir, "    metrics:\n      solve_time_p99_ms: {value: 1, tolerance: 0}\n"),
      "5:7: key 'scenarios.plus.metrics.solve_time_p99_ms': expected a metric the machine "
      "does not change, found a wall-clock timing (the gate compares no timing)");
  EXPECT_EQ(baselines_error(dir, metrics + "    metrics:\n"),
            "6:5: key 'scenarios.plus.metrics': expected each key once, found it again (first at "
            "line 4)");
  EXPECT_EQ(baselines_error(dir, "    overlays: [missing.yaml]\n" + metrics),
            "4:16: key 'scenarios.plus.overlays': expected an existing overlay file, found \"" +
                (dir / "missing.yaml").string() + "\"");
  EXPECT_EQ(baselines_error(dir, "    metrics: !!python/object:os.system {}\n"),
            "4:14: key 'scenarios.plus.metrics': expected a value without a tag, found the tag "
            "'!!python/object:os.system' (scenario files include and run nothing)");
}

TEST(RegressionGate, TheSingularOverlayIsRefusedNamingTheListSpelling) {
  const fs::path dir = fresh_dir("overlay");
  EXPECT_EQ(baselines_error(dir,
                            "    overlay: ../tuned/plus.yaml\n    metrics:\n"
                            "      tracking_rms_mm: {value: 1, tolerance: 0.1}\n"),
            "4:5: key 'scenarios.plus.overlay': expected 'overlays:' (a list, as sweep files "
            "spell it), found 'overlay:'; write 'overlays: [../tuned/plus.yaml]'");
}

TEST(RegressionGate, ABaselinesFileOverOneMebibyteIsRefusedUnread) {
  const fs::path file = fresh_dir("large") / "baselines.yaml";
  std::ofstream(file) << "# " << std::string((1 << 20) - 1, 'x') << "\n";
  EXPECT_EQ(test::error_of([&] { read_baselines(file.string()); }),
            file.string() + ": expected a baselines file of at most 1 MiB, found 1048578 bytes");
}

// --rewrite keeps the list spelling and gives each metric its rule's tolerance
TEST(RegressionGate, RewriteWritesTheRunsValuesWithTheRulesTolerances) {
  const fs::path file = fresh_dir("rewrite") / "baselines.yaml";
  std::ofstream(file) << "scenarios:\n  plus:\n    file: " << kRegression.string()
                      << "/raster.yaml\n    overlays: [" << kRegression.string()
                      << "/../tuned/plus.yaml]\n    metrics:\n"
                      << "      tracking_rms_mm: {value: 1, tolerance: 0.5}\n"
                      << "      angle_rms_deg: {value: 0.002, tolerance: 0.5}\n"
                      << "      nozzle_contacts: {value: 0, tolerance: 3}\n";
  CheckResult run;
  run.rows.push_back({"plus", "tracking_rms_mm", 1, 0.0052, 0.5, true, "ok"});
  rewrite_baselines(file.string(), run);
  const std::vector<BaselineEntry> read = read_baselines(file.string());
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].overlays_as_written,
            std::vector<std::string>{kRegression.string() + "/../tuned/plus.yaml"});
  ASSERT_EQ(read[0].metrics.size(), 3u);
  EXPECT_EQ(read[0].metrics[0].value, 0.0052);              // the run's
  EXPECT_DOUBLE_EQ(read[0].metrics[0].tolerance, 0.00026);  // 5 %
  EXPECT_EQ(read[0].metrics[1].value, 0.002);               // kept
  EXPECT_DOUBLE_EQ(read[0].metrics[1].tolerance, 0.001);    // the floor of an angle
  EXPECT_EQ(read[0].metrics[2].tolerance, 0.0);             // a nozzle contact always fails
}

}  // namespace
}  // namespace ppfc::app
