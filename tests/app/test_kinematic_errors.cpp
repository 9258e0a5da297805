// The robot's kinematic errors against references of their own:
//   - each calibrated Panda of scenarios/realism/robots/ as the run builds its
//     plant (the scenario with the file as an overlay), its MuJoCo nozzle
//     against the URDF's chain composed here with the file's numbers, read
//     by yaml-cpp and turned by rotation matrices written out here, in the
//     file's documented convention (scripts/kinematic_errors.py):
//     T_joint = Trans(dp) T_urdf R(roll, pitch, yaw), R = Rz Ry Rx;
//   - the seeded spreads (robot_error.*_std_*): over many seeds, each draw's
//     sample standard deviation is its key, and the draws are normal.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ppfc/robot_model.hpp"
#include "run/plant_errors.hpp"
#include "run/robot.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

const std::string kSource = PPFC_SOURCE_DIR;

// the rotation matrices about x, y and z, written out
Matrix3d rx(double a) {
  Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Matrix3d ry(double a) {
  Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Matrix3d rz(double a) {
  Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

// a URDF's rpy: Rz(yaw) Ry(pitch) Rx(roll)
Matrix3d rpy(const Vector3d& a) { return rz(a.z()) * ry(a.y()) * rx(a.x()); }

struct FileErrors {
  std::vector<Vector3d> offset_m, rotation_rad;
};

// robot_error.link_offset_mm and link_rotation_deg of a file, in SI
FileErrors read_file_errors(const std::string& file) {
  const YAML::Node e = YAML::LoadFile(file)["robot_error"];
  FileErrors out;
  for (int j = 0; j < 7; ++j) {
    Vector3d p, r;
    for (int a = 0; a < 3; ++a) {
      p(a) = e["link_offset_mm"][j][a].as<double>() * 1e-3;
      r(a) = e["link_rotation_deg"][j][a].as<double>() * M_PI / 180;
    }
    out.offset_m.push_back(p);
    out.rotation_rad.push_back(r);
  }
  return out;
}

// the nozzle: the URDF's joint origins with the file's edits, then the tool
Isometry3d composed(const RobotModel& m, const VectorXd& q, const FileErrors& e) {
  Isometry3d t = Isometry3d::Identity();
  for (int j = 0; j < m.dof(); ++j) {
    Isometry3d joint = Isometry3d::Identity();
    joint.translation() = e.offset_m[j] + m.joint_offsets()[j].translation();
    joint.linear() = m.joint_offsets()[j].linear() * rpy(e.rotation_rad[j]);
    Isometry3d turn = Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(q(j), m.joint_axes()[j]).toRotationMatrix();
    t = t * joint * turn;
  }
  return t * m.tool_offset();
}

TEST(KinematicErrors, EachCalibratedPandaIsItsFilesNumbersComposed) {
  const RobotModel model = test::panda_model();
  std::mt19937 rng(3);
  for (const char* robot : {"panda_2", "panda_3", "panda_4", "panda_6", "panda_7"}) {
    SCOPED_TRACE(robot);
    const std::string file = kSource + "/scenarios/realism/robots/" + robot + ".yaml";
    Scenario s = load_scenario(kSource + "/scenarios/short.yaml");
    apply_overlay(s, file);
    validate_scenario(s, "test");
    const World w = build_world(s);
    SimulatedRobot robot_as_run(w);
    Plant& plant = robot_as_run.plant();
    const FileErrors e = read_file_errors(file);
    double worst = 0, worst_axes = 0, moved = 0;
    for (int k = 0; k < 10; ++k) {
      VectorXd q = test::panda_ready_pose();
      for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.5, 0.5);
      plant.reset(q);
      const Isometry3d mujoco = plant.tool_pose(), ours = composed(model, q, e);
      worst = std::max(worst, (mujoco.translation() - ours.translation()).norm());
      worst_axes = std::max(worst_axes, (mujoco.linear() - ours.linear()).norm());
      Kinematics kin(model.dof());
      forward_kinematics(model, q, kin);
      moved = std::max(moved, (mujoco.translation() - kin.p).norm());
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst);
    RecordProperty(std::string(robot) + "_worst_m", text);
    RecordProperty(std::string(robot) + "_moved_mm", std::to_string(moved * 1e3));
    // the file's numbers composed here against MuJoCo's model: the same
    // arithmetic in another order (measured 4-5e-16 m)
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worst_axes, 1e-12);
    // and the errors matter: millimetres at the nozzle (0.5-4 mm of origins)
    EXPECT_GT(moved, 1e-3);
  }
}

// the rpy angles of a rotation (the inverse of rpy(), away from pitch +-90 deg)
Vector3d angles_of(const Matrix3d& m) {
  return {std::atan2(m(2, 1), m(2, 2)), -std::asin(m(2, 0)), std::atan2(m(1, 0), m(0, 0))};
}

struct Sample {
  double sum = 0, squares = 0, within_one = 0;
  int n = 0;
  void add(double x, double sigma) {
    sum += x;
    squares += x * x;
    within_one += std::abs(x) < sigma;
    ++n;
  }
  double mean() const { return sum / n; }
  double std() const { return std::sqrt(squares / n - mean() * mean()); }
};

TEST(KinematicErrors, EachSpreadsDrawsHaveItsKeyAsTheirStandardDeviation) {
  // the lab's spreads; 3000 seeds: 21000 joint offsets, 63000 components of
  // the others. A sample standard deviation errs by 1 / sqrt(2 n), at most
  // 0.5 % (one sigma); 2.5 % is five of them. A normal variable lies within
  // one sigma 68.27 % of the time, +-0.32 % (one sigma) for n = 21000
  RobotErrorSection section;
  section.joint_offset_std_rad = 0.0039;
  section.link_offset_std_mm = 0.7;
  section.link_rotation_std_deg = 0.17;
  Sample joints, offsets, turns;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    const RobotErrors e = plant_errors(section, 7, derive_seed(seed, 5), "test");
    for (int j = 0; j < 7; ++j) {
      joints.add(e.joint_offset(j), section.joint_offset_std_rad);
      const Vector3d turn = angles_of(e.link_rotation[j]) * 180 / M_PI;
      for (int a = 0; a < 3; ++a) {
        offsets.add(e.link_offset[j](a) * 1e3, section.link_offset_std_mm);
        turns.add(turn(a), section.link_rotation_std_deg);
      }
    }
  }
  const auto expect_normal = [](const Sample& s, double sigma, const char* key) {
    RecordProperty(std::string(key) + "_sample_std", std::to_string(s.std()));
    EXPECT_NEAR(s.std(), sigma, 0.025 * sigma) << key;
    EXPECT_NEAR(s.mean(), 0.0, 5 * sigma / std::sqrt(s.n)) << key;
    EXPECT_NEAR(s.within_one / s.n, 0.6827, 0.016) << key;
  };
  expect_normal(joints, section.joint_offset_std_rad, "joint_offset_std_rad");
  expect_normal(offsets, section.link_offset_std_mm, "link_offset_std_mm");
  expect_normal(turns, section.link_rotation_std_deg, "link_rotation_std_deg");
}

TEST(KinematicErrors, TheDrawsAddToTheExplicitValuesAndEachSpreadIsItsOwnStream) {
  // an explicit offset plus a spread: the draw is the sum; switching on a
  // second spread leaves the first one's draws as they were
  RobotErrorSection explicit_only;
  explicit_only.joint_offset_rad = {0.001, 0, 0, -0.002, 0, 0, 0.003};
  RobotErrorSection joints = explicit_only;
  joints.joint_offset_std_rad = 0.0039;
  RobotErrorSection both = joints;
  both.link_offset_std_mm = 0.7;
  const RobotErrors a = plant_errors(joints, 7, 42, "test"), b = plant_errors(both, 7, 42, "test");
  RobotErrorSection spread_only;
  spread_only.joint_offset_std_rad = 0.0039;
  const RobotErrors c = plant_errors(spread_only, 7, 42, "test");
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(a.joint_offset(j), b.joint_offset(j)) << "joint " << j;
    EXPECT_NEAR(a.joint_offset(j), explicit_only.joint_offset_rad[j] + c.joint_offset(j), 1e-15)
        << "joint " << j;
    EXPECT_TRUE(a.link_offset[j].isZero(0.0));
    EXPECT_FALSE(b.link_offset[j].isZero(0.0));
  }
}

}  // namespace
}  // namespace ppfc::app
