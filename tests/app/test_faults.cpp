// Faults during a run (scenarios/faults/): the run keeps control where it
// can, records every event in metrics.json and trace.csv, and otherwise
// stops cleanly with its metrics written and a non-zero exit code.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

struct FaultRun {
  RunMetrics metrics;
  std::string trace;  // trace.csv
  int exit = 0;
};

// the run folder of a fault scenario, this process's own (removed at its end)
fs::path fault_dir(const std::string& name) { return fs::path(test::temp_file("fault", name)); }

FaultRun run_fault(const std::string& name) {
  const fs::path dir = fault_dir(name);
  fs::remove_all(dir);
  const Scenario s =
      load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/faults/" + name + ".yaml");
  FaultRun r;
  r.metrics = run_world(build_world(s), {dir.string(), true, false, {}}).metrics;
  r.exit = exit_code(r.metrics);
  std::ifstream in(dir / "trace.csv");
  std::ostringstream text;
  text << in.rdbuf();
  r.trace = text.str();
  EXPECT_TRUE(fs::exists(dir / "metrics.json")) << name;
  return r;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Faults, DropoutsHoldTheLayerHeightAndTheRunCompletes) {
  const FaultRun r = run_fault("dropouts");
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.exit, 0);
  // 30 % of the 100 Hz samples, one per trace row (measured 360 of 1224),
  // within five binomial standard deviations
  const double rows = count(r.trace, "\n") - 1;
  const double expected = 0.3 * rows, sd = std::sqrt(rows * 0.3 * 0.7);
  EXPECT_GT(rows, 1000);
  EXPECT_NEAR(r.metrics.sensor_invalid_readings, expected, 5 * sd);
  // each row shows the latest sample; one may show in two rows when the next
  // sample arrives a step late, or be drawn after the last row
  EXPECT_NEAR(count(r.trace, "|sensor_invalid"), r.metrics.sensor_invalid_readings, 2);
  EXPECT_LT(r.metrics.layer_height_max_error_mm, 0.03);  // measured 0.0206 mm
  EXPECT_EQ(r.metrics.nozzle_contacts, 0);
}

TEST(Faults, NanReadingsAreRefusedAndCounted) {
  const FaultRun r = run_fault("nan_sensor");
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  // 20 % of the 100 Hz samples, one per trace row, within five binomial
  // standard deviations
  const double rows = count(r.trace, "\n") - 1;
  EXPECT_GT(rows, 1000);
  EXPECT_NEAR(r.metrics.sensor_nan_readings, 0.2 * rows, 5 * std::sqrt(rows * 0.2 * 0.8));
  EXPECT_NEAR(count(r.trace, "|sensor_nan"), r.metrics.sensor_nan_readings, 2);
  EXPECT_LT(r.metrics.layer_height_max_error_mm, 0.031);  // measured 0.0212 mm
}

TEST(Faults, ASensorThatSeesNothingStopsTheApproachCleanly) {
  const FaultRun r = run_fault("out_of_range");
  EXPECT_EQ(r.metrics.outcome, Outcome::approach_failed);
  EXPECT_EQ(r.exit, 1);
  EXPECT_EQ(r.metrics.printed_points, 0);
  EXPECT_EQ(r.metrics.nozzle_contacts, 0);
  EXPECT_GT(r.metrics.sensor_invalid_readings, 900);  // every sample of the 10 s approach
}

TEST(Faults, ASolverCappedAtOneIterationKeepsControl) {
  const FaultRun r = run_fault("solver_cap");
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.metrics.joint_limit_violations, 0);
  EXPECT_EQ(r.metrics.velocity_limit_violations, 0);
  EXPECT_LT(r.metrics.tracking_rms_mm, 0.34);  // measured 0.228 mm
  EXPECT_GT(r.metrics.solves_not_converged, 1000);
  EXPECT_GT(count(r.trace, "|iteration_limit"), 1000);
}

TEST(Faults, ARealTimeCutKeepsControlWithTheShiftedSolution) {
  const FaultRun r = run_fault("time_limit");
  // how far it gets depends on the machine's speed (a sanitizer build is
  // slower and may reach the scenario's time limit first, or cut so many
  // solves that the tool strays 2 mm and the run ends as lost_path): safety
  // does not
  EXPECT_TRUE(r.metrics.outcome == Outcome::completed || r.metrics.outcome == Outcome::time_limit ||
              r.metrics.outcome == Outcome::lost_path)
      << r.metrics.outcome;
  EXPECT_EQ(r.metrics.joint_limit_violations, 0);
  EXPECT_EQ(r.metrics.velocity_limit_violations, 0);
  // a run whose solves get almost no time may stray and touch the skin
  // before it is stopped as lost_path (one of six runs beside two other
  // runs did stray); one that printed the path touches nothing
  if (r.metrics.outcome == Outcome::completed) {
    EXPECT_EQ(r.metrics.nozzle_contacts, 0);
  }
  // most printing steps were cut (all of them on a slow machine)
  EXPECT_GT(r.metrics.printed_points, 20);
  EXPECT_GT(count(r.trace, "|time_limit"), r.metrics.printed_points / 2);
}

TEST(Faults, AJointAtItsLimitIsHeldThereAndNeverPassesIt) {
  const FaultRun r = run_fault("joint_limit");
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  // the true robot's limit: no physics step beyond it, although joint 7
  // starts at it (an approach that did not clip its command would take it
  // 0.3 mrad past)
  EXPECT_EQ(r.metrics.joint_limit_violations, 0);
  EXPECT_EQ(r.metrics.velocity_limit_violations, 0);
  EXPECT_GT(count(r.trace, "|command_limited"), 100);
}

TEST(Faults, ARunThatLosesThePathIsStopped) {
  const FaultRun r = run_fault("lost_path");
  EXPECT_EQ(r.metrics.outcome, Outcome::lost_path);
  EXPECT_EQ(r.exit, 1);
  // measured: 2.39 % of the path, tracking 0.166 mm at most
  EXPECT_GT(r.metrics.path_completion, 0.016);
  EXPECT_LT(r.metrics.path_completion, 0.035);
  EXPECT_GT(r.metrics.tracking_max_mm, 0.111);
}

TEST(Faults, ADestabilisedControllerEndsAsLostPathWithinTheGraceTime) {
  // a tool that leaves its path never ends a run as "completed"
  const FaultRun r = run_fault("unstable");
  EXPECT_EQ(r.metrics.outcome, Outcome::lost_path);
  EXPECT_EQ(r.exit, 1);
  EXPECT_LT(r.metrics.path_completion, 0.043);  // measured 0.029
  EXPECT_GT(r.metrics.tracking_max_mm, 2.0);    // measured 2.74 mm
  // stopped 0.2 s after the tool went beyond 2 mm: the last 21 printing rows
  // are beyond it, by the trace's own positions against achievable_path.csv
  const fs::path dir = fault_dir("unstable");
  std::ifstream path_in(dir / "achievable_path.csv");
  std::string line;
  std::getline(path_in, line);
  std::vector<Eigen::Vector3d> path;
  for (double x, y, z;
       std::getline(path_in, line) && std::sscanf(line.c_str(), "%lf,%lf,%lf", &x, &y, &z) == 3;) {
    path.emplace_back(x, y, z);
  }
  ASSERT_GT(path.size(), 10u);
  const auto distance = [&](const Eigen::Vector3d& p) {
    double best = INFINITY;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Eigen::Vector3d ab = path[k + 1] - path[k];
      const double f = std::clamp(ab.dot(p - path[k]) / ab.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (path[k] + f * ab - p).norm());
    }
    return best;
  };
  std::istringstream trace(r.trace);
  std::getline(trace, line);
  std::vector<double> far;  // per printing row: distance beyond 2 mm
  while (std::getline(trace, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (cells.size() < 28 || cells[25] != "1") continue;  // extruding
    far.push_back(distance({std::stod(cells[15]), std::stod(cells[16]), std::stod(cells[17])}));
  }
  ASSERT_GT(far.size(), 21u);
  for (size_t i = far.size() - 21; i < far.size(); ++i) EXPECT_GT(far[i], 2e-3) << "row " << i;
  EXPECT_LE(far[far.size() - 22], 2e-3);
}

TEST(Faults, AnUnreachableForearmIsRefusedBeforeTheRun) {
  const Scenario s =
      load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/faults/unreachable.yaml");
  try {
    build_world(s);
    ADD_FAILURE() << "an unreachable path was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the arm cannot reach the approach pose"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppfc::app
