// compare.md and budget.md from rows built by hand: each metric's title and
// which seed is the worst come from the metric registry, compare's best
// controller and CLIK's wins follow each metric's direction (none for a
// metric neither way better), budget's increments too, and compare's
// skin-frame columns appear when the runs have them.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compare/batch.hpp"
#include "compare/budget_report.hpp"
#include "compare/report.hpp"

namespace ppfc::app {
namespace {

using nlohmann::json;

// a run's row with the metrics given, as the tables see it
RunRow row(const std::string& controller, const std::string& source, int seed, json metrics) {
  RunRow r;
  r.scenario = "arm";
  r.controller = controller;
  r.source = source;
  r.seed = seed;
  r.run_dir = "runs/arm/" + controller + "/" + source + "/seed_" + std::to_string(seed);
  metrics["outcome"] = "completed";
  r.metrics = std::move(metrics);
  return r;
}

TEST(Budget, HigherIsBetterMetricsTakeTheSmallestSeedAndTheDropAsIncrement) {
  const std::vector<RunRow> rows = {
      row("paper", "none", 1, {{"bead_on_target", 0.9}}),
      row("paper", "none", 2, {{"bead_on_target", 0.7}}),
      row("paper", "calibration", 1, {{"bead_on_target", 0.5}}),
      row("paper", "calibration", 2, {{"bead_on_target", 0.3}}),
      row("paper", "patient", 1, {{"bead_on_target", 0.6}}),
      row("paper", "patient", 2, {{"bead_on_target", 0.6}}),
      row("paper", "all", 1, {{"bead_on_target", 0.2}}),
      row("paper", "all", 2, {{"bead_on_target", 0.1}}),
  };
  const std::string md = budget_markdown(rows, {{"bead_on_target"}}, "lab.yaml");
  EXPECT_NE(md.find("| arm | none | 0.8 (min 0.7) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| arm | all | 0.15 (min 0.1) |\n"), std::string::npos) << md;
  // drops 0.4 (calibration) and 0.2 (patient): sqrt(0.2) = 0.4472; all's 0.65
  EXPECT_NE(md.find("- arm, paper: dominant source **calibration** (+0.4 over none); "
                    "root-sum-square of the sources' increments 0.4472, all's increment +0.65\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- paper: 8/8 completed; nozzle contacts 0"), std::string::npos) << md;
}

TEST(Compare, SkinFrameColumnsAppearWhenTheRunsHaveThem) {
  const json robot = {{"tracking_rms_mm", 0.1}, {"angle_rms_deg", 0.2}};
  json truth = robot;
  truth["bead_placement_rms_mm"] = 0.25;
  truth["bead_on_target"] = 0.875;
  truth["true_gap_rms_error_mm"] = 0.03;

  const std::string today = compare_markdown({row("paper", "", 1, robot)});
  EXPECT_EQ(today.find("bead placement"), std::string::npos) << today;
  EXPECT_EQ(today.find("true gap"), std::string::npos) << today;
  const std::string md = compare_markdown({row("paper", "", 1, truth)});
  EXPECT_NE(md.find("| layer height rms error (mm) | bead placement rms (mm) | bead on target | "
                    "true gap rms error (mm) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| n/a | 0.25 | 0.875 | 0.03 |"), std::string::npos) << md;

  const std::string line = run_line(row("paper", "none", 1, truth), 1.0);
  EXPECT_NE(line.find(", bead placement rms 0.2500 mm, on target 87.5 %, 1.0 s"), std::string::npos)
      << line;
  EXPECT_EQ(run_line(row("paper", "none", 1, robot), 1.0).find("bead placement"),
            std::string::npos);
}

TEST(CompareReport, EachMetricIsJudgedByItsDirection) {
  // paper tracks better (lower), clik prints more of the path (higher), and
  // their speeds differ, neither way better
  const auto metrics = [](double tracking, double completion, double coverage, double speed) {
    return json{{"tracking_rms_mm", tracking},
                {"path_completion", completion},
                {"path_coverage", coverage},
                {"speed_along_path_p5_mm_s", speed},
                {"speed_along_path_p50_mm_s", speed}};
  };
  const std::vector<RunRow> rows = {row("paper", "", 1, metrics(0.1, 0.8, 0.7, 5.0)),
                                    row("paper", "", 2, metrics(0.3, 0.6, 0.5, 6.0)),
                                    row("clik", "", 1, metrics(0.5, 0.9, 0.9, 7.0)),
                                    row("clik", "", 2, metrics(0.7, 1.0, 0.8, 8.0))};
  const std::string md =
      compare_markdown(rows, {"tracking_rms_mm", "path_completion", "speed_along_path_p50_mm_s"});

  // the worst seed: the largest tracking, the smallest coverage, both ends of a speed
  EXPECT_NE(md.find("| arm | paper | 0.2 (max 0.3) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.6 (min 0.5) |"), std::string::npos) << md;   // paper's coverage
  EXPECT_NE(md.find("| 0.85 (min 0.8) |"), std::string::npos) << md;  // clik's coverage
  EXPECT_NE(md.find("| 5.5 (5 to 6) |"), std::string::npos) << md;    // paper's speed p5
  EXPECT_NE(md.find("| speed along path p5 (mm/s) |"), std::string::npos) << md;

  // best: the lowest tracking, the highest completion, no best speed
  EXPECT_NE(md.find("- arm: tracking rms: **paper** (0.2, clik 0.6); path completion: **clik** "
                    "(0.95, paper 0.7), CLIK beats the PPFC; speed along path p50: paper 5.5, "
                    "clik 7.5 (neither is better)\n"),
            std::string::npos)
      << md;
  // clik against paper: better where it prints more, worse where it tracks worse, and
  // the speed on neither side
  EXPECT_NE(md.find("- arm, clik against paper: **better** on path completion (0.95 against "
                    "0.7); worse on tracking rms (0.6 against 0.2)\n"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace ppfc::app
