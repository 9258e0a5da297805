// The robot's own errors (robot_error.*, encoder.*): the plant's chain
// against an independent composition of the URDF's transforms with the
// errors, the payload against the point mass's own gravity, and in closed
// loop: a joint offset moves the bead by the kinematics' own difference
// while the robot's view stays what it was; quantised encoders are read as
// multiples of their resolution.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "ppfc/robot_model.hpp"
#include "run/plant_errors.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/plant.hpp"
#include "sim/robot_errors.hpp"
#include "sim/scene.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

const std::string kSource = PPFC_SOURCE_DIR;
const std::string kScene = kSource + "/scenes/panda_printhead.xml";

// the nominal chain carrying a point mass at com (flange frame)
RobotErrors payload_only(double mass, const Vector3d& com) {
  RobotErrors e;
  e.joint_offset = VectorXd::Zero(7);
  e.link_offset.assign(7, Vector3d::Zero());
  e.link_rotation.assign(7, Eigen::Matrix3d::Identity());
  e.payload_mass = mass;
  e.payload_com = com;
  return e;
}

// the plant of the bare scene with these errors
Plant plant_with(const RobotErrors& e) {
  ModelPtr model = load_scene(kScene, "", Isometry3d::Identity(), Vector3d::Zero());
  std::vector<int> bodies;
  for (int a = 0; a < model->nu; ++a)
    bodies.push_back(model->jnt_bodyid[model->actuator_trnid[2 * a]]);
  apply_robot_errors(*model, bodies,
                     model->site_bodyid[mj_name2id(model.get(), mjOBJ_SITE, "nozzle")], e);
  return Plant(std::move(model));
}

// the nozzle by the URDF's chain, each joint's fixed transform moved by its
// link offset (in the frame before it) and turned by its link rotation (about
// its own axes), composed here
Isometry3d chain_with(const RobotModel& m, const VectorXd& q, const RobotErrors& e) {
  Isometry3d t = Isometry3d::Identity();
  for (int j = 0; j < m.dof(); ++j) {
    Isometry3d joint = m.joint_offsets()[j];
    joint.pretranslate(e.link_offset[j]);
    joint.rotate(e.link_rotation[j]);
    t = t * joint * Eigen::AngleAxisd(q(j), m.joint_axes()[j]);
  }
  return t * m.tool_offset();
}

TEST(RobotErrors, ThePlantsChainIsTheUrdfsMovedAndTurnedFrames) {
  RobotErrorSection section;
  section.link_offset_std_mm = 2.0;
  section.link_rotation_std_deg = 0.5;
  const RobotModel model = test::panda_model();
  const RobotErrors e = plant_errors(section, model.dof(), 11, "test");
  ASSERT_TRUE(e.kinematic());
  Plant plant = plant_with(e);
  std::mt19937 rng(4);
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    VectorXd q = test::panda_ready_pose();
    for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.5, 0.5);
    plant.reset(q);
    const Isometry3d mujoco = plant.tool_pose(), ours = chain_with(model, q, e);
    worst = std::max(worst, (mujoco.translation() - ours.translation()).norm());
    EXPECT_TRUE(test::near_relative(mujoco.rotation(), ours.rotation(), 0, 1e-9, "axes"));
  }
  EXPECT_LT(worst, 1e-9);
  // and the errors moved the nozzle by millimetres from the nominal chain
  Kinematics kin(model.dof());
  forward_kinematics(model, test::panda_ready_pose(), kin);
  plant.reset(test::panda_ready_pose());
  const double moved = (plant.tool_pose().translation() - kin.p).norm();
  RecordProperty("nozzle_moved_mm", std::to_string(moved * 1e3));
  EXPECT_GT(moved, 1e-3);
}

TEST(RobotErrors, APayloadWeighsItsPointMassMore) {
  // gravity's torque grows by J^T m g of the point at payload_com
  const RobotErrors e = payload_only(0.45, Vector3d(0.01, 0.0, 0.07));
  Plant with = plant_with(e), without = plant_with(RobotErrors{});
  const VectorXd q = test::panda_ready_pose();
  with.reset(q);
  without.reset(q);
  const int head = with.model()->site_bodyid[mj_name2id(with.model(), mjOBJ_SITE, "nozzle")];
  EXPECT_NEAR(with.model()->body_mass[head] - without.model()->body_mass[head], 0.45, 1e-12);
  // the point in the world, and its Jacobian
  const Isometry3d flange = without.tool_pose() * Eigen::Translation3d(0, 0, -0.12);
  const Vector3d point = flange * e.payload_com;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac(3, 7);
  mj_jac(without.model(), without.data(), jac.data(), nullptr, point.data(), head);
  const VectorXd expected = jac.transpose() * Vector3d(0, 0, 0.45 * 9.81);
  EXPECT_TRUE(test::near_relative(VectorXd(with.bias_forces() - without.bias_forces()), expected,
                                  1e-9, 1e-9, "gravity"));
}

TEST(RobotErrors, TheJointLoopsModelIsTheRobotWithoutThePayload) {
  // what the loop's computed torque assumes: the plant less the point mass,
  // which is the plant without it, weight and inertia alike
  const RobotErrors e = payload_only(0.6, Vector3d(-0.015, 0.01, 0.08));
  Plant with = plant_with(e), without = plant_with(RobotErrors{});
  const int head = with.model()->site_bodyid[mj_name2id(with.model(), mjOBJ_SITE, "nozzle")];
  UnknownPayload payload(e.payload_mass, e.payload_com, head);
  std::mt19937 rng(9);
  for (int k = 0; k < 10; ++k) {
    VectorXd q = test::panda_ready_pose();
    for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.6, 0.6);
    with.reset(q);
    without.reset(q);
    payload.update(with);
    EXPECT_TRUE(
        test::near_relative(payload.bias(), VectorXd(without.bias_forces()), 1e-9, 1e-9, "bias"));
    EXPECT_TRUE(test::near_relative(payload.mass_matrix(), without.mass_matrix(), 1e-9, 1e-9,
                                    "mass matrix"));
    EXPECT_GT((with.mass_matrix() - without.mass_matrix()).norm(), 1e-4);
  }
}

Scenario plus_without_calibration(const std::vector<std::string>& sets) {
  Scenario s = load_scenario(kSource + "/scenarios/nominal.yaml");
  apply_overlay(s, kSource + "/scenarios/tuned/plus.yaml");
  apply_override_string(s, "calibration.translation_mm=[0,0,0]");
  apply_override_string(s, "calibration.rotation_deg=[0,0,0]");
  for (const std::string& set : sets) apply_override_string(s, set);
  validate_scenario(s, "test");
  return s;
}

TEST(RobotErrors, AJointOffsetMovesTheBeadByTheKinematicsOwnDifference) {
  // 2 mrad on joint 4: the plant's nozzle is FK(q + offset) where the
  // controller reads q. The layer-height loop removes the part along the
  // skin's normal; of the part along the skin, the bead shows the part
  // across the path (a bead moved along its own line lands on that line)
  const fs::path dir = test::fresh_dir("robot_errors", "offset");
  RunOptions options;
  options.quiet = true;
  options.keep_trace = true;
  const RunMetrics none = run_world(build_world(plus_without_calibration({})), options).metrics;
  options.out_dir = dir.string();
  // a registration that does not absorb it (calibration.absorbs_robot_errors false)
  const RunResult r = run_world(
      build_world(plus_without_calibration({"robot_error.joint_offset_rad=[0,0,0,0.002,0,0,0]",
                                            "calibration.absorbs_robot_errors=false"})),
      options);
  ASSERT_EQ(r.metrics.outcome, Outcome::completed);
  const RobotModel model = test::panda_model();
  Kinematics at(model.dof()), off(model.dof());
  VectorXd offset = VectorXd::Zero(7);
  offset(3) = 0.002;
  const World w = build_world(plus_without_calibration({}));
  double sum = 0, sum_along = 0;
  int n = 0;
  for (const TraceRow& row : r.trace) {
    if (!row.extruding) continue;
    forward_kinematics(model, row.q, at);
    forward_kinematics(model, row.q + offset, off);
    const Vector3d d = off.p - at.p;
    const Vector3d tangential = d - d.dot(at.n) * at.n;
    // across the plan's segment the robot was printing
    const int k = std::min(row.k_hat, w.path.size() - 2);
    const Vector3d e = (w.path.point(k + 1) - w.path.point(k)).normalized();
    const Vector3d across = at.n.cross(e).normalized();
    sum += std::pow(tangential.dot(across), 2);
    sum_along += tangential.squaredNorm();
    ++n;
  }
  const double predicted = std::sqrt(sum / n) * 1e3;
  RecordProperty("predicted_across_mm", std::to_string(predicted));
  RecordProperty("tangential_rms_mm", std::to_string(std::sqrt(sum_along / n) * 1e3));
  RecordProperty("bead_placement_rms_mm", std::to_string(r.metrics.bead_placement_rms_mm));
  RecordProperty("tracking_rms_mm", std::to_string(r.metrics.tracking_rms_mm));
  RecordProperty("tracking_rms_mm_without", std::to_string(none.tracking_rms_mm));
  RecordProperty("angle_rms_deg", std::to_string(r.metrics.angle_rms_deg));
  RecordProperty("angle_rms_deg_without", std::to_string(none.angle_rms_deg));
  EXPECT_NEAR(r.metrics.bead_placement_rms_mm, predicted, 0.15 * predicted);
  EXPECT_GT(predicted, 0.15) << "the offset moves the tip by 0.22 mm across the path";
  // the robot's own view: it follows its plan as before (measured: tracking
  // 0.00384 against 0.00284 mm, angle 0.0077 against 0.0115 deg; each bound
  // 1.5 times the difference)
  EXPECT_NEAR(r.metrics.tracking_rms_mm, none.tracking_rms_mm, 0.0015);
  EXPECT_NEAR(r.metrics.angle_rms_deg, none.angle_rms_deg, 0.0057);

  // a registration made with this robot absorbs the offset where the
  // approach starts: what is left is its change across the print
  options.out_dir.clear();
  const RunResult absorbed = run_world(
      build_world(plus_without_calibration({"robot_error.joint_offset_rad=[0,0,0,0.002,0,0,0]"})),
      options);
  RecordProperty("absorbed_bead_placement_rms_mm",
                 std::to_string(absorbed.metrics.bead_placement_rms_mm));
  EXPECT_LT(absorbed.metrics.bead_placement_rms_mm, 0.8 * r.metrics.bead_placement_rms_mm);
  RecordProperty("absorbed_tracking_rms_mm", std::to_string(absorbed.metrics.tracking_rms_mm));
  EXPECT_NEAR(absorbed.metrics.tracking_rms_mm, none.tracking_rms_mm, 0.00036);  // 0.00308 mm
}

TEST(RobotErrors, QuantisedEncodersAreReadAsMultiplesOfTheirResolution) {
  const fs::path dir = test::fresh_dir("robot_errors", "quantised");
  Scenario s = load_scenario(kSource + "/scenarios/short.yaml");
  apply_override_string(s, "encoder.resolution_rad=1e-5");
  validate_scenario(s, "test");
  RunOptions options;
  options.quiet = true;
  options.keep_trace = true;
  const RunResult r = run_world(build_world(s), options);
  ASSERT_EQ(r.metrics.outcome, Outcome::completed);
  double worst = 0;
  for (const TraceRow& row : r.trace) {
    for (Eigen::Index j = 0; j < row.q.size(); ++j) {
      worst = std::max(worst, std::abs(row.q(j) / 1e-5 - std::round(row.q(j) / 1e-5)));
    }
  }
  EXPECT_LT(worst, 1e-6);
  // their velocities are differences of such angles over a physics step
  for (const TraceRow& row : r.trace) {
    for (Eigen::Index j = 0; j < row.qd.size(); ++j) {
      const double steps = row.qd(j) * 1e-3 / 1e-5;
      ASSERT_NEAR(steps, std::round(steps), 1e-6);
    }
  }
}

}  // namespace
}  // namespace ppfc::app
