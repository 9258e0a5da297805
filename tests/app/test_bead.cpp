// The bead's volume per mm (metrics/bead.hpp): on synthetic traces, where the
// coefficient of variation is known by hand, and in closed loop on the short
// scenario, where a head that follows the tool's speed must lay a more even
// bead than the paper's constant-flow head.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "metrics/bead.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

constexpr double kDt = 0.01;       // s, the control period
constexpr double kArea = 0.64e-6;  // m^2: 0.8 mm x 0.8 mm
constexpr double kSpeed = 5e-3;    // m/s

// a tool moving along x while extruding: `steps` intervals at each speed in turn
std::vector<TraceRow> straight_trace(const std::vector<std::pair<double, int>>& legs) {
  std::vector<TraceRow> trace;
  TraceRow row;
  row.extruding = true;
  trace.push_back(row);
  for (const auto& [speed, steps] : legs) {
    for (int i = 0; i < steps; ++i) {
      row.t += kDt;
      row.p.x() += speed * kDt;
      trace.push_back(row);
    }
  }
  return trace;
}

ExtruderSettings head(FlowMode mode, double response = 0.05) {
  ExtruderSettings e;
  e.mode = mode;
  e.area = kArea;
  e.path_speed = kSpeed;
  e.response = response;
  return e;
}

TEST(BeadVolume, ConstantSpeedLaysAnEvenBeadInBothModes) {
  // 20.05 mm at 5 mm/s: 20 whole bins of 1 mm
  const std::vector<TraceRow> trace = straight_trace({{kSpeed, 401}});
  for (FlowMode mode : {FlowMode::constant_flow, FlowMode::speed_proportional}) {
    const BeadVolume b = bead_volume(trace, head(mode));
    ASSERT_EQ(b.bins.size(), 20u);
    EXPECT_LT(b.cv, 1e-9);
    // every bin holds the nominal 0.64 mm^3 per mm, and so does every row
    EXPECT_NEAR(b.bins[7], 0.64, 1e-9);
    for (double v : b.per_row) EXPECT_NEAR(v, 0.64, 1e-9);
  }
}

TEST(BeadVolume, HalfSpeedOverHalfThePath) {
  // 10 mm at 5 mm/s, then 10 mm (and a partial bin) at 2.5 mm/s
  const std::vector<TraceRow> trace = straight_trace({{kSpeed, 200}, {kSpeed / 2, 401}});
  // constant flow: 0.64 mm^3/mm on the first ten bins, twice that on the last
  // ten; mean 0.96, std 0.32, cv 1/3
  const BeadVolume flow = bead_volume(trace, head(FlowMode::constant_flow));
  ASSERT_EQ(flow.bins.size(), 20u);
  EXPECT_NEAR(flow.bins[0], 0.64, 1e-9);
  EXPECT_NEAR(flow.bins[19], 1.28, 1e-9);
  EXPECT_NEAR(flow.cv, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(flow.per_row.back(), 1.28, 1e-9);

  // speed proportional: the flow lags the slow-down by 50 ms, leaving about
  // area * (5 - 2.5) mm/s * 50 ms = 0.08 mm^3 too much in the bins after it:
  // at most 0.08 / 0.64 = 1/8 of one bin in 20, cv <= (1/8) sqrt(19) / 20
  const BeadVolume lagged = bead_volume(trace, head(FlowMode::speed_proportional));
  ASSERT_EQ(lagged.bins.size(), 20u);
  EXPECT_GT(lagged.cv, 1e-3);  // the lag shows
  EXPECT_LT(lagged.cv, 0.125 * std::sqrt(19.0) / 20.0 * 1.01);
  EXPECT_NEAR(lagged.bins[0], 0.64, 1e-9);
  EXPECT_NEAR(lagged.bins[19], 0.64, 1e-9);
  // without a lag the head keeps the bead exactly even
  EXPECT_LT(bead_volume(trace, head(FlowMode::speed_proportional, 0.0)).cv, 1e-9);
}

TEST(BeadVolume, AToolThatStopsPilesItsVolumeIntoOneBinFinitely) {
  // 5 mm, one second standing still, 5 mm more
  const std::vector<TraceRow> trace = straight_trace({{kSpeed, 100}, {0.0, 100}, {kSpeed, 101}});
  const BeadVolume b = bead_volume(trace, head(FlowMode::constant_flow));
  ASSERT_EQ(b.bins.size(), 10u);
  // the bin it stood in gets 1 s x 3.2e-3 mm^3/ms = 3.2 mm^3 more
  double total = 0;
  for (double v : b.bins) total += v;
  EXPECT_NEAR(total, 10 * 0.64 + 3.2, 1e-9);
  EXPECT_TRUE(std::isfinite(b.cv));
  for (double v : b.per_row) EXPECT_TRUE(std::isfinite(v));
  // standing still: Q / the 0.01 mm/s floor
  EXPECT_NEAR(b.per_row[150], 3.2e-9 / 1e-5 * 1e6, 1e-6);
}

TEST(BeadVolume, RowsWithoutExtrusionLayNothing) {
  std::vector<TraceRow> trace = straight_trace({{kSpeed, 401}});
  for (std::size_t i = 0; i < 100; ++i) trace[i].extruding = false;
  const BeadVolume b = bead_volume(trace, head(FlowMode::constant_flow));
  EXPECT_TRUE(std::isnan(b.per_row[50]));
  // 301 intervals of 0.05 mm while extruding: 15 whole bins
  EXPECT_EQ(b.bins.size(), 15u);
  EXPECT_LT(b.cv, 1e-9);
}

TEST(BeadVolume, SpeedProportionalHeadLaysAMoreEvenBeadInClosedLoop) {
  const std::string file = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
  const RunMetrics flow =
      run_world(build_world(load_scenario(file)), {"", true, false, {}}).metrics;
  const RunMetrics proportional =
      run_world(build_world(load_scenario(file, {"extruder.mode=speed_proportional"})),
                {"", true, false, {}})
          .metrics;
  ASSERT_EQ(flow.outcome, Outcome::completed);
  ASSERT_EQ(proportional.outcome, Outcome::completed);
  // the same motion: only the bead differs
  EXPECT_EQ(flow.tracking_rms_mm, proportional.tracking_rms_mm);
  // measured: 0.399 at a constant flow (the turns slow the tool down),
  // 0.0667 at a flow in proportion to the speed; each bound within 1.5 times
  EXPECT_GT(flow.bead_volume_cv, 0.27);
  EXPECT_LT(flow.bead_volume_cv, 0.59);
  EXPECT_LT(proportional.bead_volume_cv, 0.1);
}

}  // namespace
}  // namespace ppfc::app
