// What a study writes, read back another way: compare.csv's cells against
// runs made independently from each run folder's scenario.yaml (which must
// hold the same settings: read and written again it is the same text), and
// the gate's JUnit XML parsed as XML by Debian's python3.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "check/check.hpp"
#include "common/csv.hpp"
#include "compare/compare.hpp"
#include "metrics/metric_cells.hpp"
#include "metrics/metric_facts.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// a value of metrics.json as a study's cell shows it: a double (null is NaN)
// with metric_cell's 17 digits, an integer in full, a string as it is
std::string cell_text(const nlohmann::json& value) {
  if (value.is_null()) return metric_cell(std::numeric_limits<double>::quiet_NaN());
  if (value.is_number_float()) return metric_cell(value.get<double>());
  if (value.is_number_integer()) return std::to_string(value.get<long long>());
  return value.get<std::string>();
}

TEST(ReadBack, CompareRowsAreWhatIndependentRunsOfTheirScenarioYamlGive) {
  const fs::path dir = test::fresh_dir("readback", "compare");
  CompareOptions o;
  o.scenarios = {kShort};
  o.controllers = {"paper", "clik"};
  o.seeds = 1;
  o.out_dir = (dir / "out").string();
  o.data_dir = PPFC_SOURCE_DIR;
  ASSERT_EQ(run_compare(o).failures, 0);

  const CsvTable table = read_csv(dir / "out" / kCompareCsv);
  ASSERT_EQ(table.rows.size(), 2u);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(table.header.begin(), table.header.end(), name);
    EXPECT_NE(it, table.header.end()) << name;
    return static_cast<std::size_t>(it - table.header.begin());
  };
  for (const std::vector<std::string>& row : table.rows) {
    const fs::path run_dir = dir / "out" / row[column("run_dir")];
    // the folder's scenario.yaml holds every setting: written again, the same
    // text below its first line (which names the file it was resolved from)
    const Scenario s = load_scenario((run_dir / "scenario.yaml").string());
    const auto settings = [](const std::string& text) { return text.substr(text.find('\n')); };
    EXPECT_EQ(settings(to_yaml(s)), settings(test::read_text(run_dir / "scenario.yaml")));
    // run independently from it, every metric is the row's (the clock's aside)
    const fs::path again = dir / ("again_" + row[column("controller")]);
    RunOptions options;
    options.out_dir = again.string();
    options.quiet = true;
    const RunResult r = run_world(build_world(s), options);
    // every key of the independent run's metrics.json that the machine does
    // not change, none left out: the file, not the registry, lists them
    const nlohmann::json metrics = nlohmann::json::parse(test::read_text(again / "metrics.json"));
    std::size_t compared = 0, skipped = 0;
    for (const auto& [name, value] : metrics.items()) {
      // (scenario_hash names the file the scenario was read from: here the run folder's)
      if (depends_on_machine(name) || name == "seed" || name == "scenario" ||
          name == "scenario_hash") {
        ++skipped;
        continue;
      }
      EXPECT_EQ(row[column(name)], cell_text(value)) << row[column("controller")] << " " << name;
      ++compared;
    }
    RecordProperty("compared_" + row[column("controller")], std::to_string(compared));
    RecordProperty("left_out_" + row[column("controller")], std::to_string(skipped));
    // and no column of the table is anything but a label or a key of the file
    for (const std::string& name : table.header) {
      const bool label =
          name == "scenario" || name == "controller" || name == "seed" || name == "run_dir";
      EXPECT_TRUE(label || metrics.contains(name)) << name;
    }
    EXPECT_EQ(row[column("outcome")], outcome_text(r.metrics.outcome));
  }
}

TEST(ReadBack, TheGatesJunitIsXmlWithACaseForEveryCheckAndAFailureForEveryMiss) {
  const fs::path dir = test::fresh_dir("readback", "junit");
  CheckOptions o;
  o.only = {"raster"};
  o.sets = {"controller.k_d=8000"};  // a tenth of the gain: tracking fails
  const CheckResult result =
      run_check(std::string(PPFC_SOURCE_DIR) + "/scenarios/regression/baselines.yaml", o);
  int failures = 0;
  for (const CheckRow& row : result.rows) failures += !row.pass;
  ASSERT_GT(failures, 0);
  const fs::path xml = dir / "gate.xml";
  write_junit(result, xml.string());

  // ElementTree refuses what is not well-formed XML; it counts the elements
  const fs::path counts = dir / "counts.txt";
  const std::string command =
      "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1])"
      ".getroot(); print(len(r.findall('.//testcase')), len(r.findall('.//failure')))\" '" +
      xml.string() + "' > '" + counts.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::read_text(xml);
  std::ifstream in(counts);
  int cases = -1, failed = -1;
  in >> cases >> failed;
  EXPECT_EQ(cases, static_cast<int>(result.rows.size()));
  EXPECT_EQ(failed, failures);
}

}  // namespace
}  // namespace ppfc::app
