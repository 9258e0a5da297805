// The regression gate: main passes against its baselines, a deliberately
// worsened controller (a tenth of k_d) fails it, and the outputs CI reads
// (the table, JUnit XML) say which metric moved.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "check/check.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kBaselines =
    std::string(PPFC_SOURCE_DIR) + "/scenarios/regression/baselines.yaml";

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RegressionGate, PassesOnMainAndFailsWithATenthOfKd) {
  const CheckResult main_result = run_check(kBaselines);
  EXPECT_TRUE(main_result.passed) << check_table(main_result);
  EXPECT_GT(main_result.rows.size(), 40u);

  const CheckResult worse = run_check(kBaselines, {"controller.k_d=8000"});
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

  const fs::path xml = fs::path(::testing::TempDir()) / "ppfc_regression.xml";
  write_junit(worse, xml.string());
  const std::string text = read(xml);
  EXPECT_NE(text.find("<testsuite name=\"ppfc-sim check\""), std::string::npos);
  EXPECT_NE(text.find("<failure message=\"WORSE\">tracking_rms_mm"), std::string::npos) << text;
}

TEST(RegressionGate, MalformedBaselinesNameTheLine) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ppfc_gate";
  fs::create_directories(dir);
  const fs::path file = dir / "baselines.yaml";
  std::ofstream(file) << "scenarios:\n  raster:\n    file: " << PPFC_SOURCE_DIR
                      << "/scenarios/regression/raster.yaml\n    metrics:\n"
                      << "      tracking_rms: {value: 1, tolerance: 0.1}\n";
  try {
    run_check(file.string());
    ADD_FAILURE() << "accepted an unknown metric";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() +
                  ":5:7: key 'scenarios.raster.metrics.tracking_rms': not a numeric "
                  "metric of metrics.json");
  }
  std::ofstream(file) << "scenarios:\n  plus:\n    file: " << PPFC_SOURCE_DIR
                      << "/scenarios/regression/raster.yaml\n    overlay: missing.yaml\n"
                      << "    metrics:\n      tracking_rms_mm: {value: 1, tolerance: 0.1}\n";
  try {
    run_check(file.string());
    ADD_FAILURE() << "accepted a missing overlay";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() +
                                         ":4:14: key 'scenarios.plus.overlay': expected an "
                                         "existing overlay file, found \"" +
                                         (dir / "missing.yaml").string() + "\"");
  }
}

}  // namespace
}  // namespace ppfc::app
