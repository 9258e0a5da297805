// The rangefinder's clock and its mount's compensation, against the run's own
// clock and against the geometry of the skin it reads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run/rangefinder.hpp"
#include "surface/skin.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

// a sensor without noise or quantisation, sampling at rate_hz
RangefinderSection exact_sensor(double rate_hz, double latency_ms = 0.0) {
  RangefinderSection cfg;
  cfg.noise_std_mm = 0;
  cfg.resolution_mm = 0;
  cfg.rate_hz = rate_hz;
  cfg.latency_ms = latency_ms;
  return cfg;
}

// the range the skin shows at step k: a different one each step, so that a
// reading names the step whose sample it is (through the model's mm and
// back, to rounding)
double range_at(int k) { return 1e-3 + 1e-9 * k; }
long step_of(const SensorReading& r) { return std::lround((r.value - 1e-3) / 1e-9); }

// The run's clock as the plant keeps it: MuJoCo adds its step to its time
// (mj_step), so the instant of control step k is a sum of 10 k steps of 1 ms,
// off k * 10 ms by rounding (7e-9 s after 600 s). The sensor at 100 Hz is
// read at each control instant as the run loop reads it (every sample falls
// on one); each instant's reading must be that instant's sample, or, with a
// latency of two periods, the one taken two instants before, for the whole of
// a 600 s run (the time limit's default).
void expect_every_sample_on_time(double latency_ms, int late_by) {
  RangefinderModel sensor(rangefinder_config(exact_sensor(100.0, latency_ms)), 1);
  double t = 0.0;
  for (int k = 0; k < 60000; ++k) {
    sensor.observe(t, range_at(k));
    ASSERT_TRUE(sensor.reading().valid || k < late_by) << "control step " << k << ", t " << t;
    if (k >= late_by) {
      ASSERT_EQ(step_of(sensor.reading()), k - late_by)
          << "control step " << k << " (t = " << t << " s)";
    }
    ASSERT_EQ(sensor.samples(), k + 1) << "control step " << k;
    for (int i = 0; i < 10; ++i) t += 1e-3;
  }
}

TEST(RangefinderClock, EverySampleIsTakenAtItsInstantOverTenMinutesOfThePlantsClock) {
  expect_every_sample_on_time(0.0, 0);
}

TEST(RangefinderClock, EveryReadingArrivesAfterItsLatencyOverTenMinutesOfThePlantsClock) {
  expect_every_sample_on_time(20.0, 2);
}

// 200 Hz read after every 1 ms physics step (off the 10 ms control grid, as
// the run loop reads it with half a step's tolerance): two samples per
// control period, each of the step its time falls on, for 600 s
TEST(RangefinderClock, TwoHundredHertzOffTheControlGridKeepsItsClockForTenMinutes) {
  RangefinderModel sensor(rangefinder_config(exact_sensor(200.0)), 1);
  double t = 0.0;
  for (int step = 0; step < 600000; ++step) {
    sensor.observe(t, range_at(step), 0.5e-3);
    if (step % 5 == 0) {
      ASSERT_EQ(step_of(sensor.reading()), step) << "physics step " << step;
      ASSERT_EQ(sensor.samples(), step / 5 + 1) << "physics step " << step;
    }
    t += 1e-3;
  }
}

// The generated forearm without bumps or wound, in its own frame: the upper
// half of the elliptic cylinder (y / 35 mm)^2 + (z / 30 mm)^2 = 1 along x,
// at 0.5 mm (its chords lie within 1 um of the ellipse)
SkinSection plain_forearm() {
  SkinSection skin;
  skin.length_mm = 40.0;
  skin.bumps = 0;
  skin.wound_depth_mm = 0.0;
  skin.resolution_mm = 0.5;
  return skin;
}

// the ellipse's height at y (m)
double height(double y) { return 30e-3 * std::sqrt(1.0 - (y * y) / (35e-3 * 35e-3)); }

// the tool with its axis straight down (its z along -z), its y along -y,
// the nozzle at (0, y, z)
Eigen::Isometry3d tool_down(double y, double z) {
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  tool.translation() = Eigen::Vector3d(0, y, z);
  return tool;
}

TEST(RangefinderCompensation, AParallelMountBesideTheNozzleReadsTheGapOnACurvedSkin) {
  // the sensor 15 mm beside the tip (tool y: skin -y), looking along the
  // axis; the nozzle 0.8 mm over the skin at y = 5 mm, so the spot is at
  // y = -10 mm, where the skin is 0.94 mm lower
  const RobotModel model = test::panda_model();
  RangefinderSection cfg = exact_sensor(100.0);
  cfg.offset_mm = {0, 15, 0};
  const SurfaceQuery truth(generate_skin(plain_forearm(), 1));
  const double y0 = 5e-3, gap = 0.8e-3, z = height(y0) + gap;
  const double range = z - height(y0 - 15e-3);  // analytic, along the beam
  EXPECT_NEAR(
      truth.ray(Eigen::Vector3d(0, y0 - 15e-3, z), -Eigen::Vector3d::UnitZ(), 0.05)->distance,
      range, 1e-6);
  // without the head's correction the mount reads the gap at the spot
  RangefinderModel plain(rangefinder_config(cfg), 1);
  plain.observe(0.0, range);
  EXPECT_NEAR(plain.reading().value - gap, height(y0) - height(y0 - 15e-3), 1e-12);
  EXPECT_NEAR(height(y0) - height(y0 - 15e-3), 0.9429e-3, 1e-7);
  // planned on the true skin: the correction is the height difference, and
  // the reading the gap at the nozzle
  const PlannedSurfaceCompensation head(rangefinder_config(cfg), model, truth);
  const double correction = head.correction(tool_down(y0, z));
  EXPECT_NEAR(correction, height(y0) - height(y0 - 15e-3), 2e-6);
  RangefinderModel compensated(rangefinder_config(cfg), 1);
  compensated.observe(0.0, range, RangefinderModel::kDueTolerance, correction);
  EXPECT_NEAR(compensated.reading().value, gap, 2e-6);
  // where the planned skin is not under the spot: no reading
  compensated.observe(0.01, range, RangefinderModel::kDueTolerance,
                      head.correction(tool_down(0.2, z)));
  EXPECT_FALSE(compensated.reading().valid);
}

// A sensor's window that dives from 50 mm above the forearm into it and out
// again, seven times, at 0.07 mm a sample (a window's pace against the skin
// in the lab preset): at each sample SkinSide answers as the ellipse does,
// away from its 1 um chords, and as a query of its own does everywhere
TEST(SkinSide, AWindowDivingInAndOutOfTheForearmIsOnTheEllipsesSide) {
  const SurfaceQuery truth(generate_skin(plain_forearm(), 1));
  SkinSide side(truth);
  int changes = 0;
  bool before = false;
  for (int k = 0; k < 20000; ++k) {
    const double s = k * 0.07e-3;  // along the window's path
    const double y = 20e-3 * std::sin(s / 0.13), x = 10e-3 * std::sin(s / 0.31);
    const double z = height(y) + 26e-3 * std::cos(s / 0.03) + 24e-3;  // 50 mm above to 2 mm below
    const Eigen::Vector3d p(x, y, z);
    const bool in = side.inside(p);
    EXPECT_EQ(in, inside(truth, p)) << "sample " << k;
    if (std::abs(z - height(y)) > 2e-6) {
      EXPECT_EQ(in, z < height(y)) << "sample " << k;
    }
    if (k > 0 && in != before) ++changes;
    before = in;
  }
  EXPECT_EQ(changes, 14);  // in and out, seven times
}

TEST(RangefinderCompensation, ACalibrationErrorLeavesTheDifferenceOfTheTwoSkinsHeightDifferences) {
  // planned on the true skin moved by the nominal error's translation
  // (0.3 mm across the arm, 1.97 mm up: the nozzle is then inside the
  // planned skin): the reading is off by the true height difference minus
  // the planned one, [h(y0) - h(y0 - 15)] - [h(y0 - t) - h(y0 - 15 - t)]
  // (nozzles where the sensor, at the tip's height, is still over the skin)
  const RobotModel model = test::panda_model();
  RangefinderSection cfg = exact_sensor(100.0);
  cfg.offset_mm = {0, 15, 0};
  const double ty = 0.3e-3, tz = 1.97e-3;
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0, ty, tz);
  const SurfaceQuery planned(generate_skin(plain_forearm(), 1).transformed(moved));
  const PlannedSurfaceCompensation head(rangefinder_config(cfg), model, planned);
  for (const double y0 : {-10e-3, 0.0, 5e-3, 7e-3}) {
    const double gap = 0.8e-3, z = height(y0) + gap;
    const double range = z - height(y0 - 15e-3);
    const double left =
        (height(y0) - height(y0 - 15e-3)) - (height(y0 - ty) - height(y0 - 15e-3 - ty));
    RangefinderModel sensor(rangefinder_config(cfg), 1);
    sensor.observe(0.0, range, RangefinderModel::kDueTolerance, head.correction(tool_down(y0, z)));
    EXPECT_NEAR(sensor.reading().value - gap, left, 2e-6) << "y0 " << y0;
    std::printf("nozzle at y = %+.0f mm: the reading is off by %+.4f mm (predicted %+.4f)\n",
                y0 * 1e3, (sensor.reading().value - gap) * 1e3, left * 1e3);
  }
}

}  // namespace
}  // namespace ppfc::app
