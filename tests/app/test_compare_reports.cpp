// compare.md and budget.md from rows built by hand: each metric's title and
// which seed is the worst come from the metric registry, compare's best
// controller and CLIK's wins follow each metric's direction (none for a
// metric neither way better), budget's increments too, and compare's
// skin-frame columns are there.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "budget/budget_markdown.hpp"
#include "compare/compare_markdown.hpp"
#include "compare/controller_runs.hpp"

namespace ppfc::app {
namespace {

// a run's row with the metrics given (every other one 0), as the tables see it
StudyRow row(const std::string& controller, const std::string& source, int seed,
             const RunMetrics& metrics) {
  StudyRow r;
  r.labels = {"arm", controller, source, std::to_string(seed),
              "runs/arm/" + controller + "/" + source + "/seed_" + std::to_string(seed)};
  r.metrics = metrics;
  return r;
}

// the rows as a study of scenario, controller, source, seed and run_dir
StudyRows study(std::vector<StudyRow> rows) {
  return {{"scenario", "controller", "source", "seed", "run_dir"}, std::move(rows)};
}

RunMetrics on_target(double v) {
  RunMetrics m;
  m.bead_on_target = v;
  return m;
}

TEST(Budget, HigherIsBetterMetricsTakeTheSmallestSeedAndTheDropAsIncrement) {
  const StudyRows rows = study({
      row("paper", "none", 1, on_target(0.9)),
      row("paper", "none", 2, on_target(0.7)),
      row("paper", "calibration", 1, on_target(0.5)),
      row("paper", "calibration", 2, on_target(0.3)),
      row("paper", "patient", 1, on_target(0.6)),
      row("paper", "patient", 2, on_target(0.6)),
      row("paper", "all", 1, on_target(0.2)),
      row("paper", "all", 2, on_target(0.1)),
  });
  const std::string md = budget_markdown(rows, {{MetricId::bead_on_target}}, "lab.yaml");
  EXPECT_NE(md.find("| arm | none | 0.8 (min 0.7) |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| arm | all | 0.15 (min 0.1) |\n"), std::string::npos) << md;
  // drops 0.4 (calibration) and 0.2 (patient): sqrt(0.2) = 0.4472; all's 0.65
  EXPECT_NE(md.find("- arm, paper: dominant source **calibration** (+0.4 over none); "
                    "root-sum-square of the sources' increments 0.4472, all's increment +0.65\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- paper: 8/8 completed; nozzle contacts 0"), std::string::npos) << md;
}

TEST(Compare, SkinFrameColumnsAreThere) {
  RunMetrics truth;
  truth.tracking_rms_mm = 0.1;
  truth.angle_rms_deg = 0.2;
  truth.layer_height_rms_error_mm = 0.0125;
  truth.bead_placement_rms_mm = 0.25;
  truth.bead_on_target = 0.875;
  truth.true_gap_rms_error_mm = 0.03;
  const std::string md = compare_markdown(study({row("paper", "", 1, truth)}));
  EXPECT_NE(md.find("| layer height rms error (mm) | bead placement rms (mm) | bead on target | "
                    "true gap rms error (mm) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.0125 | 0.25 | 0.875 | 0.03 |"), std::string::npos) << md;

  StudyRow timed = row("paper", "none", 1, truth);
  timed.seconds = 1.0;
  const std::string line = run_line("runs/arm/paper/none/seed_1", timed);
  EXPECT_NE(line.find(": completed, tracking rms 0.1000 mm (max 0.0000), angle rms 0.2000 deg, "
                      "layer height rms 0.0125 mm, bead volume cv 0.000, bead placement rms "
                      "0.2500 mm, on target 87.5 %, 1.0 s"),
            std::string::npos)
      << line;
  StudyRow failed = row("paper", "none", 1, truth);
  failed.metrics.reset();
  failed.error = "the scene did not load";
  EXPECT_EQ(run_line("runs/x", failed), "runs/x: error: the scene did not load");
}

TEST(CompareReport, EachMetricIsJudgedByItsDirection) {
  // paper tracks better (lower), clik prints more of the path (higher), and
  // their speeds differ, neither way better
  const auto metrics = [](double tracking, double completion, double coverage, double speed) {
    RunMetrics m;
    m.tracking_rms_mm = tracking;
    m.path_completion = completion;
    m.path_coverage = coverage;
    m.speed_along_path_p5_mm_s = speed;
    m.speed_along_path_p50_mm_s = speed;
    return m;
  };
  const StudyRows rows = study({row("paper", "", 1, metrics(0.1, 0.8, 0.7, 5.0)),
                                row("paper", "", 2, metrics(0.3, 0.6, 0.5, 6.0)),
                                row("clik", "", 1, metrics(0.5, 0.9, 0.9, 7.0)),
                                row("clik", "", 2, metrics(0.7, 1.0, 0.8, 8.0))});
  const std::string md = compare_markdown(
      rows,
      {MetricId::tracking_rms_mm, MetricId::path_completion, MetricId::speed_along_path_p50_mm_s});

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
