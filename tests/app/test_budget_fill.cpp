// budget.md of a wound filled in layers: the fill's tables after the truth
// metrics', the scan named as the source that costs the fill's rms most
// (rows made here, one per source and seed), and none for a print without
// a fill.

#include <gtest/gtest.h>

#include <string>

#include "budget/budget_markdown.hpp"

namespace ppfc::app {
namespace {

StudyRows rows_of(bool filled) {
  StudyRows rows;
  rows.label_columns = {"scenario", "controller", "seed", "source", "run_dir"};
  const std::vector<std::pair<std::string, double>> sources = {
      {"none", 0.09}, {"calibration", 0.11}, {"scan", 0.15}, {"all", 0.16}};
  for (const auto& [source, rms] : sources) {
    for (int seed = 1; seed <= 2; ++seed) {
      RunMetrics m;
      m.outcome = Outcome::completed;
      m.bead_placement_rms_mm = 0.1;
      if (filled) {
        m.fill_rms_error_mm = rms + 0.001 * seed;
        m.fill_volume_ratio = 1.0 - rms;
        m.fill_within_fraction = 1.0 - 2.0 * rms;
      }
      rows.rows.push_back(
          {{"wound_fill", "plus", std::to_string(seed), source, "runs"}, m, "", "", 0});
    }
  }
  return rows;
}

TEST(BudgetFill, AFilledWoundGetsTheFillsTablesAndTheirDominantSource) {
  const std::string md = budget_markdown(rows_of(true), budget_metrics(), "lab.yaml");
  ASSERT_NE(md.find("## fill rms error (mm)"), std::string::npos) << md;
  EXPECT_NE(md.find("## fill volume ratio\n"), std::string::npos);
  EXPECT_EQ(md.find("## fill volume ratio, the robot's view"), std::string::npos);
  // the fill's rms: the scan's increment over none is the largest (0.06 against 0.02)
  const std::size_t table = md.find("## fill rms error (mm)");
  const std::size_t dominant = md.find("dominant source", table);
  ASSERT_NE(dominant, std::string::npos);
  EXPECT_EQ(md.substr(dominant, 26), "dominant source **scan** (");
  EXPECT_EQ(budget_markdown(rows_of(false), budget_metrics(), "lab.yaml").find("## fill"),
            std::string::npos);
}

}  // namespace
}  // namespace ppfc::app
