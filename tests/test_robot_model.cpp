#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "ppfc/robot_model.hpp"

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using ppfc::Kinematics;
using ppfc::LimitOverrides;
using ppfc::RobotModel;

const std::string kPandaUrdf = PPFC_SOURCE_DIR "/assets/panda/panda_printhead.urdf";
constexpr double kPi = 3.14159265358979323846;
constexpr unsigned kSeed = 20240611;

// docs/panda.md, modified DH: (a_{i-1}, d_i, alpha_{i-1}) for joints 1..7, then the flange
struct DhRow {
  double a, d, alpha;
};
constexpr DhRow kDh[8] = {{0, 0.333, 0},
                          {0, 0, -kPi / 2},
                          {0, 0.316, kPi / 2},
                          {0.0825, 0, kPi / 2},
                          {-0.0825, 0.384, -kPi / 2},
                          {0, 0, kPi / 2},
                          {0.088, 0, kPi / 2},
                          {0, 0.107, 0}};
constexpr double kNozzleOffset = 0.12;  // tool frame 0.12 m along the flange z

// docs/panda.md limits
const double kQMax[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
const double kQMin[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
const double kQdMax[7] = {2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100};

const RobotModel& panda() {
  static const RobotModel model =
      RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_tool");
  return model;
}

// one comparison helper: failing index, both values and the seed
::testing::AssertionResult matrices_near(const MatrixXd& actual, const MatrixXd& expected,
                                         double rtol, double atol, unsigned seed) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  }
  for (Eigen::Index j = 0; j < actual.cols(); ++j) {
    for (Eigen::Index i = 0; i < actual.rows(); ++i) {
      const double a = actual(i, j), e = expected(i, j);
      const double tol = atol + rtol * std::max(std::abs(a), std::abs(e));
      if (!(std::abs(a - e) <= tol)) {
        return ::testing::AssertionFailure()
               << "at (" << i << ", " << j << "): " << a << " vs expected " << e << " (diff "
               << a - e << ", tol " << tol << "), seed " << seed;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

VectorXd random_q(const RobotModel& model, std::mt19937& rng) {
  VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    q[i] = std::uniform_real_distribution<double>(model.q_min()[i], model.q_max()[i])(rng);
  }
  return q;
}

VectorXd random_vector(int n, std::mt19937& rng) {
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
  return v;
}

Isometry3d rot_x(double angle) { return Isometry3d(Eigen::AngleAxisd(angle, Vector3d::UnitX())); }
Isometry3d rot_z(double angle) { return Isometry3d(Eigen::AngleAxisd(angle, Vector3d::UnitZ())); }
Isometry3d trans_x(double d) { return Isometry3d(Eigen::Translation3d(d, 0, 0)); }
Isometry3d trans_z(double d) { return Isometry3d(Eigen::Translation3d(0, 0, d)); }

// the DH chain on its own: T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i) TransZ(d_i)
struct DhChain {
  std::vector<Isometry3d> joints;  // frame i, z along joint i
  Isometry3d flange, tool;
};

DhChain dh_chain(const VectorXd& q) {
  DhChain chain;
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    t = t * rot_x(kDh[i].alpha) * trans_x(kDh[i].a) * rot_z(q[i]) * trans_z(kDh[i].d);
    chain.joints.push_back(t);
  }
  chain.flange = t * rot_x(kDh[7].alpha) * trans_x(kDh[7].a) * trans_z(kDh[7].d);
  chain.tool = chain.flange * trans_z(kNozzleOffset);
  return chain;
}

// geometric jacobian of the DH frames: [z_i x (p - o_i); z_i]
MatrixXd dh_jacobian(const DhChain& chain) {
  MatrixXd jac(6, 7);
  const Vector3d p = chain.tool.translation();
  for (int i = 0; i < 7; ++i) {
    const Vector3d z = chain.joints[i].linear().col(2);
    jac.col(i) << z.cross(p - chain.joints[i].translation()), z;
  }
  return jac;
}

TEST(RobotModel, LoadsSevenPandaJoints) {
  const RobotModel& model = panda();
  ASSERT_EQ(model.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model.joint_names()[i], "panda_joint" + std::to_string(i + 1));
    EXPECT_TRUE(model.joint_axes()[i].isApprox(Vector3d::UnitZ(), 1e-15));
  }
  EXPECT_EQ(model.joint_offsets().size(), 7u);
}

TEST(RobotModel, KinematicsMatchesIndependentDhChain) {
  const RobotModel& model = panda();
  Kinematics kin(model.dof());
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 200; ++trial) {
    const VectorXd q = random_q(model, rng);
    ppfc::forward_kinematics(model, q, kin);
    const DhChain dh = dh_chain(q);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_TRUE(matrices_near(kin.p, dh.tool.translation(), 0, 1e-12, kSeed));
    ASSERT_TRUE(matrices_near(kin.R, dh.tool.linear(), 0, 1e-12, kSeed));
    ASSERT_TRUE(matrices_near(kin.n, dh.tool.linear().col(2), 0, 1e-12, kSeed));
    ASSERT_TRUE(matrices_near(kin.J, dh_jacobian(dh), 0, 1e-12, kSeed));
  }
}

TEST(RobotModel, FlangeCheckValueFromPandaFacts) {
  const RobotModel flange = RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_flange");
  VectorXd q(7);
  q << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  Kinematics kin(7);
  ppfc::forward_kinematics(flange, q, kin);
  EXPECT_TRUE(matrices_near(kin.p, Vector3d(0.3069, 0, 0.5903), 0, 1e-4, 0));
  EXPECT_TRUE(matrices_near(kin.n, Vector3d(0, 0, -1), 0, 1e-4, 0));

  // the nozzle tip sits 0.12 m further along the same axis
  Kinematics tool(7);
  ppfc::forward_kinematics(panda(), q, tool);
  EXPECT_TRUE(matrices_near(tool.p, kin.p + kNozzleOffset * kin.n, 0, 1e-15, 0));
  EXPECT_TRUE(matrices_near(tool.R, kin.R, 0, 0, 0));
}

// central differences of p and of log(R(q+h) R(q-h)^T)
MatrixXd numeric_jacobian(const RobotModel& model, const VectorXd& q) {
  Kinematics plus(model.dof()), minus(model.dof());
  MatrixXd jac(6, model.dof());
  for (int l = 0; l < model.dof(); ++l) {
    const double h =
        std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(q[l]));
    VectorXd qp = q, qm = q;
    qp[l] += h;
    qm[l] -= h;
    ppfc::forward_kinematics(model, qp, plus);
    ppfc::forward_kinematics(model, qm, minus);
    const Eigen::AngleAxisd turn(Matrix3d(plus.R * minus.R.transpose()));
    jac.col(l) << (plus.p - minus.p) / (2 * h), turn.angle() * turn.axis() / (2 * h);
  }
  return jac;
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  const RobotModel& model = panda();
  Kinematics kin(model.dof());
  std::mt19937 rng(kSeed + 1);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd q = random_q(model, rng);
    ppfc::forward_kinematics(model, q, kin);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_TRUE(matrices_near(kin.J, numeric_jacobian(model, q), 1e-6, 1e-6, kSeed + 1));
  }
}

// (19b) against central differences of J_p(q) qd
TEST(RobotModel, PositionJacobianDerivativeMatchesFiniteDifferences) {
  const RobotModel& model = panda();
  const int n = model.dof();
  Kinematics kin(n), plus(n), minus(n);
  Eigen::Matrix3Xd analytic(3, n), numeric(3, n);
  std::mt19937 rng(kSeed + 2);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd q = random_q(model, rng);
    const VectorXd qd = random_vector(n, rng);
    ppfc::forward_kinematics(model, q, kin);
    ppfc::position_jacobian_derivative(kin, qd, analytic);
    for (int l = 0; l < n; ++l) {
      const double h =
          std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(q[l]));
      VectorXd qp = q, qm = q;
      qp[l] += h;
      qm[l] -= h;
      ppfc::forward_kinematics(model, qp, plus);
      ppfc::forward_kinematics(model, qm, minus);
      numeric.col(l) = (plus.J.topRows<3>() * qd - minus.J.topRows<3>() * qd) / (2 * h);
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_TRUE(matrices_near(analytic, numeric, 1e-6, 1e-6, kSeed + 2));
  }
}

TEST(RobotModel, LimitsEqualPandaFacts) {
  const RobotModel& model = panda();
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(model.q_min()[i], kQMin[i]) << "joint " << i + 1;
    EXPECT_EQ(model.q_max()[i], kQMax[i]) << "joint " << i + 1;
    EXPECT_EQ(model.qd_max()[i], kQdMax[i]) << "joint " << i + 1;
  }
}

TEST(RobotModel, OverridesAndMarginReplaceUrdfLimits) {
  LimitOverrides overrides;
  overrides.q_min = VectorXd::Constant(7, -1.0);
  overrides.qd_max = VectorXd::Constant(7, 0.5);
  overrides.position_margin = 1e-3;
  const RobotModel model =
      RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_tool", overrides);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(model.q_min()[i], -1.0 + 1e-3);
    EXPECT_DOUBLE_EQ(model.q_max()[i], kQMax[i] - 1e-3);
    EXPECT_EQ(model.qd_max()[i], 0.5);
  }
}

// a two-link arm whose second joint is given as xml
std::string arm_urdf(const std::string& second_joint) {
  return R"(<robot name="arm">
  <link name="base"/> <link name="upper"/> <link name="lower"/> <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/> <child link="upper"/> <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/>
  </joint>
  )" + second_joint +
         R"(
  <joint name="tip_joint" type="fixed">
    <parent link="lower"/> <child link="tip"/> <origin xyz="0.1 0 0"/>
  </joint>
</robot>)";
}

std::string elbow(const std::string& type, const std::string& inner) {
  return R"(<joint name="elbow" type=")" + type + R"(">
    <parent link="upper"/> <child link="lower"/> <origin xyz="0.3 0 0"/> )" +
         inner + "</joint>";
}

// the message of the ppfc::Error thrown by f, or "" if none
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ppfc::Error& e) {
    return e.what();
  }
  return "";
}

TEST(RobotModel, ContinuousJointHasInfinitePositionLimits) {
  const std::string xml =
      arm_urdf(elbow("continuous", R"(<axis xyz="0 1 0"/> <limit velocity="3" effort="1"/>)"));
  LimitOverrides overrides;
  overrides.position_margin = 1e-3;
  const RobotModel model = RobotModel::from_urdf_string(xml, "base", "tip", overrides);
  ASSERT_EQ(model.dof(), 2);
  EXPECT_EQ(model.q_min()[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.q_max()[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(model.qd_max()[1], 3.0);
}

// non-z axes and fixed joints in the middle against the product of offsets and axis rotations
TEST(RobotModel, GeneralAxesMatchProductOfJointOffsets) {
  const std::string xml = R"(<robot name="skew">
  <link name="a"/> <link name="b"/> <link name="c"/> <link name="d"/> <link name="e"/>
  <joint name="j1" type="revolute"> <parent link="a"/> <child link="b"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/> <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/> </joint>
  <joint name="fix" type="fixed"> <parent link="b"/> <child link="c"/>
    <origin xyz="0 0.4 0" rpy="0.5 0 0.7"/> </joint>
  <joint name="j2" type="continuous"> <parent link="c"/> <child link="d"/>
    <origin xyz="0.2 0 0" rpy="0 0.4 0"/> <axis xyz="0 0 -1"/>
    <limit velocity="1" effort="1"/> </joint>
  <joint name="j3" type="revolute"> <parent link="d"/> <child link="e"/>
    <origin xyz="0 0 0.25" rpy="-0.6 0.1 0.2"/> <axis xyz="1 2 3"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/> </joint>
</robot>)";
  const RobotModel model = RobotModel::from_urdf_string(xml, "a", "e");
  ASSERT_EQ(model.dof(), 3);
  EXPECT_TRUE(model.joint_axes()[2].isApprox(Vector3d(1, 2, 3).normalized(), 1e-15));
  Kinematics kin(3);
  std::mt19937 rng(kSeed + 3);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = random_vector(3, rng);
    Isometry3d t = Isometry3d::Identity();
    for (int i = 0; i < 3; ++i) {
      t = t * model.joint_offsets()[i] * Eigen::AngleAxisd(q[i], model.joint_axes()[i]);
    }
    t = t * model.tool_offset();
    ppfc::forward_kinematics(model, q, kin);
    ASSERT_TRUE(matrices_near(kin.p, t.translation(), 0, 1e-12, kSeed + 3));
    ASSERT_TRUE(matrices_near(kin.R, t.linear(), 0, 1e-12, kSeed + 3));
    ASSERT_TRUE(matrices_near(kin.J, numeric_jacobian(model, q), 1e-6, 1e-6, kSeed + 3));
  }
}

TEST(RobotModelErrors, MissingLinksNameTheLinkAndFile) {
  std::string msg =
      error_of([] { RobotModel::from_urdf_file(kPandaUrdf, "panda_link99", "panda_tool"); });
  EXPECT_NE(msg.find("panda_link99"), std::string::npos) << msg;
  EXPECT_NE(msg.find(kPandaUrdf), std::string::npos) << msg;
  msg = error_of([] { RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "nozzle"); });
  EXPECT_NE(msg.find("nozzle"), std::string::npos) << msg;
}

TEST(RobotModelErrors, ToolNotBelowBase) {
  const std::string msg =
      error_of([] { RobotModel::from_urdf_file(kPandaUrdf, "panda_link3", "panda_link1"); });
  EXPECT_NE(msg.find("panda_link1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("panda_link3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not below"), std::string::npos) << msg;
}

TEST(RobotModelErrors, OverrideOfWrongSize) {
  LimitOverrides overrides;
  overrides.q_max = VectorXd::Zero(6);
  const std::string msg = error_of(
      [&] { RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_tool", overrides); });
  EXPECT_NE(msg.find("q_max"), std::string::npos) << msg;
  EXPECT_NE(msg.find("6"), std::string::npos) << msg;
  EXPECT_NE(msg.find("7"), std::string::npos) << msg;
}

TEST(RobotModelErrors, MarginLeavingNoRangeNamesTheJoint) {
  LimitOverrides overrides;
  overrides.position_margin = 1.6;  // joint 4's range is 3.002 rad, the narrowest
  const std::string msg = error_of(
      [&] { RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_tool", overrides); });
  EXPECT_NE(msg.find("panda_joint4"), std::string::npos) << msg;
  overrides.position_margin = -1e-3;
  EXPECT_NE(error_of([&] {
              RobotModel::from_urdf_file(kPandaUrdf, "panda_link0", "panda_tool", overrides);
            }).find("position_margin"),
            std::string::npos);
}

TEST(RobotModelErrors, BadJointsNameTheJointAndSource) {
  struct Case {
    std::string joint, needle;
  };
  const std::vector<Case> cases = {
      {elbow("prismatic",
             R"(<axis xyz="1 0 0"/> <limit lower="0" upper="1" velocity="1" effort="1"/>)"),
       "prismatic"},
      {elbow("floating", ""), "floating"},
      {elbow("planar", R"(<axis xyz="0 0 1"/>)"), "planar"},
      {elbow("continuous", R"(<axis xyz="0 0 1"/>)"), "velocity"},
      {elbow("revolute",
             R"(<axis xyz="0 0 1"/> <limit lower="-1" upper="1" velocity="0" effort="1"/>)"),
       "velocity"},
      {elbow("revolute",
             R"(<axis xyz="0 0 0"/> <limit lower="-1" upper="1" velocity="1" effort="1"/>)"),
       "axis"},
      {elbow("revolute", R"(<axis xyz="0 0 1"/> <limit upper="-1" velocity="1" effort="1"/>)"),
       "q_min"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(
        [&] { RobotModel::from_urdf_string(arm_urdf(c.joint), "base", "tip", {}, "arm.urdf"); });
    EXPECT_NE(msg.find("elbow"), std::string::npos) << c.joint << "\n-> " << msg;
    EXPECT_NE(msg.find(c.needle), std::string::npos) << c.joint << "\n-> " << msg;
    EXPECT_NE(msg.find("arm.urdf"), std::string::npos) << msg;
  }
}

TEST(RobotModelErrors, UnreadableInput) {
  std::string msg =
      error_of([] { RobotModel::from_urdf_string("<robot", "a", "b", {}, "bad.urdf"); });
  EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
  // a revolute joint without <limit> is rejected by urdfdom, whose reason is passed on
  msg = error_of(
      [] { RobotModel::from_urdf_string(arm_urdf(elbow("revolute", "")), "base", "tip"); });
  EXPECT_NE(msg.find("elbow"), std::string::npos) << msg;
  msg = error_of([] { RobotModel::from_urdf_file("/nonexistent/arm.urdf", "a", "b"); });
  EXPECT_NE(msg.find("/nonexistent/arm.urdf"), std::string::npos) << msg;
}

}  // namespace
