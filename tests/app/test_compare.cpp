// ppfc-sim compare on the short CI scenario: the table's rows are the runs'
// metrics, the Markdown names the best controller, --resume runs nothing
// again and refuses an edited input, and bad controllers and overlays are
// refused before any run.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "ppfc/error.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

fs::path fresh_dir(const std::string& name) { return test::fresh_dir("compare", name); }

std::string read(const fs::path& file) { return test::read_text(file); }

std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read(file));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

CompareOptions options(const fs::path& dir, std::vector<std::string> controllers) {
  CompareOptions o;
  o.scenarios = {kShort};
  o.controllers = std::move(controllers);
  o.seeds = 2;
  o.out_dir = dir.string();
  o.data_dir = PPFC_SOURCE_DIR;
  return o;
}

TEST(Compare, TableOfPaperAndClikOverTwoSeeds) {
  const fs::path dir = fresh_dir("table");
  const CompareOutcome first = run_compare(options(dir, {"paper", "clik"}));
  EXPECT_EQ(first.runs, 4);
  EXPECT_EQ(first.skipped, 0);
  EXPECT_EQ(first.failures, 0);

  const auto rows = read_csv(dir / kCompareCsv);
  ASSERT_EQ(rows.size(), 5u);  // the header and 4 runs
  const std::vector<std::string>& header = rows[0];
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + 4),
            (std::vector<std::string>{"scenario", "controller", "seed", "run_dir"}));
  EXPECT_EQ(header, compare_columns());
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t tracking = column("tracking_rms_mm");
  ASSERT_LT(tracking, header.size());
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"paper", "1"}, {"paper", "2"}, {"clik", "1"}, {"clik", "2"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[0], "short");
    EXPECT_EQ(row[1], expected[i].first);
    EXPECT_EQ(row[2], expected[i].second);
    EXPECT_EQ(row[3], "runs/short/" + row[1] + "/seed_" + row[2]);
    EXPECT_EQ(row[column("outcome")], "completed");
    // the run folder's own metrics, with its seed and controller
    std::ifstream in(dir / row[3] / "metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in);
    EXPECT_EQ(std::stod(row[tracking]), m.at("tracking_rms_mm").get<double>());
    EXPECT_EQ(m.at("seed").get<int>(), std::stoi(row[2]));
    const Scenario s = load_scenario((dir / row[3] / "scenario.yaml").string());
    EXPECT_EQ(s.controller.kind == ControllerKind::clik, row[1] == "clik");
  }
  // the two controllers move differently, and so do the two seeds
  EXPECT_NE(rows[1][tracking], rows[3][tracking]);
  EXPECT_NE(rows[1][column("scenario_hash")], rows[2][column("scenario_hash")]);

  const std::string md = read(dir / kCompareMd);
  EXPECT_NE(md.find("| short | paper | "), std::string::npos) << md;
  EXPECT_NE(md.find("| short | clik | "), std::string::npos) << md;
  EXPECT_NE(md.find("2/2 completed"), std::string::npos) << md;
  EXPECT_NE(md.find("- short: tracking rms: **"), std::string::npos) << md;
  EXPECT_NE(md.find("; angle rms: **"), std::string::npos) << md;
  EXPECT_NE(md.find("; layer height rms error: **"), std::string::npos) << md;
  // the best on tracking is the one with the lower mean of the csv's values
  const double paper = (std::stod(rows[1][tracking]) + std::stod(rows[2][tracking])) / 2;
  const double clik = (std::stod(rows[3][tracking]) + std::stod(rows[4][tracking])) / 2;
  EXPECT_NE(md.find(std::string("tracking rms: **") + (paper < clik ? "paper" : "clik") + "**"),
            std::string::npos)
      << md;

  // --resume: nothing runs again, the table is the same
  const std::string csv = read(dir / kCompareCsv);
  CompareOptions again = options(dir, {"paper", "clik"});
  again.resume = true;
  const CompareOutcome second = run_compare(again);
  EXPECT_EQ(second.runs, 0);
  EXPECT_EQ(second.skipped, 4);
  EXPECT_EQ(read(dir / kCompareCsv), csv);
  // without it, the folder is refused
  EXPECT_THROW(run_compare(options(dir, {"paper", "clik"})), Error);
}

TEST(Compare, ResumeRunsOnlyWhatIsMissing) {
  const fs::path dir = fresh_dir("resume");
  CompareOptions o = options(dir, {"paper"});
  o.seeds = 1;
  ASSERT_EQ(run_compare(o).runs, 1);
  o.seeds = 2;
  o.resume = true;
  const CompareOutcome r = run_compare(o);
  EXPECT_EQ(r.runs, 1);
  EXPECT_EQ(r.skipped, 1);
  EXPECT_EQ(read_csv(dir / kCompareCsv).size(), 3u);
}

// the batch engine's one rule for an edited input: --resume refuses it,
// naming the row, and keeps the table; --restart runs every run again
TEST(Compare, ResumeRefusesAnEditedOverlayAndRestartRunsItAgain) {
  const fs::path dir = fresh_dir("edited");
  const fs::path overlay = dir / "gains.yaml";
  std::ofstream(overlay) << "controller:\n  k_d: 1.0e+06\n";
  CompareOptions o = options(dir / "out", {"paper", overlay.string()});
  o.seeds = 1;
  ASSERT_EQ(run_compare(o).runs, 2);
  const std::string before = read(dir / "out" / kCompareCsv);
  std::ofstream(overlay) << "controller:\n  k_d: 2.0e+06\n";
  o.resume = true;
  const std::string refused = test::error_of([&] { run_compare(o); });
  EXPECT_NE(refused.find(":3: short, gains, 1, runs/short/gains/seed_1: its scenario_hash was "),
            std::string::npos)
      << refused;
  EXPECT_EQ(read(dir / "out" / kCompareCsv), before);
  o.resume = false;
  o.restart = true;
  const CompareOutcome r = run_compare(o);
  EXPECT_EQ(r.runs, 2);
  EXPECT_EQ(r.skipped, 0);
  const Scenario s = load_scenario((dir / "out/runs/short/gains/seed_1/scenario.yaml").string());
  EXPECT_EQ(s.controller.k_d, 2.0e6);
}

TEST(Compare, UnknownControllerIsRefusedWithTheValidNames) {
  const fs::path dir = fresh_dir("unknown");
  try {
    run_compare(options(dir, {"paper", "mpc"}));
    ADD_FAILURE() << "mpc was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'mpc'"), std::string::npos) << what;
    EXPECT_NE(what.find("paper, plus, clik"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "runs"));
  EXPECT_THROW(resolve_controllers({"clik", "clik"}, PPFC_SOURCE_DIR), Error);
}

TEST(Compare, OverlaysAreNamedByTheirStem) {
  const fs::path dir = fresh_dir("overlay");
  const fs::path file = dir / "stiff.yaml";
  std::ofstream(file) << "# a test overlay\ncontroller:\n  k_d: 1.0e+06\n";
  const auto c = resolve_controllers({"plus", file.string()}, PPFC_SOURCE_DIR);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name, "plus");
  EXPECT_EQ(c[1].name, "stiff");
  Scenario s = load_scenario(kShort);
  apply_overlay(s, file.string());
  EXPECT_EQ(s.controller.k_d, 1.0e6);
  // the shipped plus overlay loads and changes the gains it names
  Scenario plus = load_scenario(kShort);
  apply_overlay(plus, c[0].overlay);
  EXPECT_NE(plus.controller.k_d, load_scenario(kShort).controller.k_d);
}

TEST(Compare, OverlayWithABadKeyNamesFileAndLine) {
  const fs::path dir = fresh_dir("bad_overlay");
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "# written by hand\ncontroller:\n  k_d: 8.0e+07\n  k_x: 1.0\n";
  Scenario s = load_scenario(kShort);
  try {
    apply_overlay(s, file.string());
    ADD_FAILURE() << "k_x was accepted";
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file.string() + ":4:3: key 'controller.k_x': unknown key", 0), 0u) << what;
  }
  // a value out of range names its line too, and compare stops before any run
  std::ofstream(file) << "controller:\n  horizon: -3\n";
  EXPECT_THROW(apply_overlay(s, file.string()), ScenarioError);
  try {
    run_compare(options(dir / "out", {file.string()}));
    ADD_FAILURE() << "horizon -3 was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":2:3: key 'controller.horizon'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "runs"));
}

}  // namespace
}  // namespace ppfc::app
