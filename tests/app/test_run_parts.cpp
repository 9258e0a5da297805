// Parts of a run: the rangefinder model, seeded draws and the approach IK.

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "ppfc/error.hpp"
#include "run/ik.hpp"
#include "run/rangefinder.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

TEST(Random, SameSeedSameDrawsAndSaneMoments) {
  Random a(42), b(42), c(43);
  double sum = 0, sum_sq = 0;
  bool differs = false;
  for (int i = 0; i < 100000; ++i) {
    const double x = a.normal();
    ASSERT_EQ(x, b.normal());
    differs |= x != c.normal();
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / 1e5, 0.0, 0.02);
  EXPECT_NEAR(sum_sq / 1e5, 1.0, 0.02);
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
}

TEST(Rangefinder, NoiseResolutionAndOffset) {
  RangefinderSection cfg;
  cfg.noise_std_mm = 0.01;
  cfg.resolution_mm = 0.001;
  cfg.offset_mm = {0, 0, -20.0};  // 20 mm behind the nozzle tip along the axis
  cfg.rate_hz = 1000;
  RangefinderModel sensor(rangefinder_config(cfg), 7);
  double sum = 0, sum_sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    sensor.observe(i * 1e-3, 20.8e-3);  // the sensor sees 20.8 mm: a gap of 0.8 mm
    const SensorReading& r = sensor.reading();
    ASSERT_TRUE(r.valid);
    const double mm = r.value * 1e3;
    // on the resolution grid
    ASSERT_NEAR(mm + 20.0, std::round((mm + 20.0) / 0.001) * 0.001, 1e-9);
    sum += mm - 0.8;
    sum_sq += (mm - 0.8) * (mm - 0.8);
  }
  EXPECT_NEAR(sum / n, 0.0, 5e-4);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 5e-4);
}

TEST(Rangefinder, RateLatencyRangeAndDropouts) {
  RangefinderSection cfg;
  cfg.noise_std_mm = 0;
  cfg.resolution_mm = 0;
  cfg.rate_hz = 100;
  cfg.latency_ms = 20;
  cfg.max_range_mm = 10;
  RangefinderModel sensor(rangefinder_config(cfg), 1);
  // a ramp observed at 1 kHz: readings change every 10 ms and lag by 20 ms
  for (int i = 0; i <= 100; ++i) sensor.observe(i * 1e-3, 1e-3 + i * 1e-5);
  // at t = 0.1 s the newest delivered sample was taken at 0.08 s
  EXPECT_NEAR(sensor.reading().value, 1e-3 + 80 * 1e-5, 1e-12);
  // out of range and no hit: invalid
  sensor.observe(0.2, 11e-3);
  EXPECT_FALSE(sensor.reading().valid);
  sensor.observe(0.3, -1);
  EXPECT_FALSE(sensor.reading().valid);

  cfg.latency_ms = 0;
  cfg.dropout_prob = 0.25;
  RangefinderModel lossy(rangefinder_config(cfg), 3);
  int invalid = 0;
  for (int i = 0; i < 4000; ++i) {
    lossy.observe(i * 0.01, 1e-3);
    invalid += !lossy.reading().valid;
  }
  EXPECT_NEAR(invalid / 4000.0, 0.25, 0.03);
  EXPECT_EQ(lossy.invalid_samples(), invalid);
}

// a sensor without noise or quantisation, sampling at rate_hz
RangefinderSection exact_sensor(double rate_hz) {
  RangefinderSection cfg;
  cfg.noise_std_mm = 0;
  cfg.resolution_mm = 0;
  cfg.rate_hz = rate_hz;
  return cfg;
}

TEST(Rangefinder, AMountBesideTheNozzleReadsTheGapFromItsGeometry) {
  // 15 mm beside the tip, 20 mm above it, aimed at the point 0.8 mm below the
  // tip: on a flat skin square to the nozzle that point is the beam's spot
  RangefinderSection cfg = exact_sensor(1000);
  cfg.offset_mm = {0, 15, -20};
  cfg.direction = {0, -15, 20.8};
  RangefinderModel sensor(rangefinder_config(cfg), 1);
  const double range = std::sqrt(15.0 * 15.0 + 20.8 * 20.8) * 1e-3;
  EXPECT_NEAR(rangefinder_config(cfg).direction.norm(), 1.0, 1e-15);
  EXPECT_NEAR(sensor.gap_of_range(range), 0.8e-3, 1e-15);
  sensor.observe(0.0, range);
  EXPECT_NEAR(sensor.reading().value, 0.8e-3, 1e-15);
  // 0.1 mm more range along the beam is 0.1 d_z mm more gap
  sensor.observe(1e-3, range + 0.1e-3);
  EXPECT_NEAR(sensor.reading().value, 0.8e-3 + 0.1e-3 * 20.8 / std::sqrt(15.0 * 15.0 + 20.8 * 20.8),
              1e-15);
  // the tip sensor's reading is the range itself, bit for bit
  RangefinderSection tip;
  EXPECT_EQ(rangefinder_config(tip).direction, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(RangefinderModel(rangefinder_config(tip), 1).gap_of_range(0.8e-3), 0.8e-3);
}

TEST(Rangefinder, ASurfaceBiasShiftsEveryRange) {
  RangefinderSection cfg = exact_sensor(100);
  cfg.surface_bias_mm = 0.04;
  RangefinderModel sensor(rangefinder_config(cfg), 1);
  sensor.observe(0.0, 0.8e-3);
  EXPECT_NEAR(sensor.reading().value, 0.84e-3, 1e-15);
}

TEST(Rangefinder, ALostSampleRepeatsTheLastValidOneForTheHoldTime) {
  // at 1 kHz with a 5 ms results lock: five lost samples read as the last
  // valid one, the sixth is invalid
  RangefinderSection cfg = exact_sensor(1000);
  cfg.hold_ms = 5;
  RangefinderModel sensor(rangefinder_config(cfg), 1);
  sensor.observe(0.0, 0.9e-3);
  const double held = sensor.reading().value;
  EXPECT_NEAR(held, 0.9e-3, 1e-18);
  for (int i = 1; i <= 5; ++i) {
    sensor.observe(i * 1e-3, -1);
    ASSERT_TRUE(sensor.reading().valid) << i << " ms after the last valid sample";
    EXPECT_EQ(sensor.reading().value, held);
  }
  sensor.observe(6e-3, -1);
  EXPECT_FALSE(sensor.reading().valid);
  sensor.observe(7e-3, 1.0e-3);
  EXPECT_NEAR(sensor.reading().value, 1.0e-3, 1e-18);
  // without a hold a lost sample is invalid at once
  cfg.hold_ms = 0;
  RangefinderModel plain(rangefinder_config(cfg), 1);
  plain.observe(0.0, 0.9e-3);
  plain.observe(1e-3, -1);
  EXPECT_FALSE(plain.reading().valid);
}

TEST(ApproachIk, ReachesPoseWithAxis) {
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  const Eigen::VectorXd seed = test::panda_ready_pose();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    // targets around the print area, the axis tilted up to 30 deg from straight down
    const Eigen::Vector3d p(test::uniform(rng, 0.35, 0.55), test::uniform(rng, -0.1, 0.1),
                            test::uniform(rng, 0.15, 0.3));
    const Eigen::Vector3d tilt = 0.5 * test::random_unit(rng);
    const Eigen::Vector3d n =
        (Eigen::Vector3d(0, 0, -1) + tilt - tilt.z() * Eigen::Vector3d::UnitZ()).normalized();
    const IkResult r = solve_tool_ik(model, p, n, seed);
    ASSERT_TRUE(r.converged) << "trial " << trial << ": " << r.position_error << " m, "
                             << r.axis_error << " rad";
    forward_kinematics(model, r.q, kin);
    EXPECT_LT((kin.p - p).norm(), 1e-9);
    EXPECT_LT(kin.n.cross(n).norm(), 1e-9);
    EXPECT_GT(kin.n.dot(n), 0);
    EXPECT_TRUE((r.q.array() >= model.q_min().array()).all());
    EXPECT_TRUE((r.q.array() <= model.q_max().array()).all());
  }
}

TEST(World, TheStartNeedsOneAngleForEveryJointOfTheChain) {
  const std::string file = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
  const Scenario s = load_scenario(file, {"robot.initial_q=[0, 0, 0, -1, 0, 1, 0, 0]"});
  try {
    build_world(s);
    ADD_FAILURE() << "8 angles for a 7-joint chain were accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file + ": key 'robot.initial_q': expected 7 numbers, one per joint of the "
                                "chain panda_link0 to panda_tool in ",
                         0),
              0u)
        << what;
    EXPECT_NE(what.find(", found 8"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace ppfc::app
