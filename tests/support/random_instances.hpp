#pragma once

// Seeded random OCP instances for the tests: random q within the limits, a
// curving path near the tool, random x0 = (q0, qd0), u0 and mu, and a fixed
// K_hat. Optional scenarios press the instance against the joint limits so
// that (14b,c) is active at the optimum.

#include <Eigen/Core>
#include <algorithm>
#include <random>

#include "ppfc/ocp.hpp"
#include "test_support.hpp"

namespace ppfc::test {

enum class LimitScenario {
  none,      // q0 at least 0.05 rad inside the limits, |qd0| <= 0.5 rad/s
  position,  // some joints within 3 mrad of a position limit, moving towards it
  velocity,  // velocity limits shrunk to 15 %, qd0 near them, u0 pushing past
};

inline const char* to_string(LimitScenario s) {
  switch (s) {
    case LimitScenario::none:
      return "none";
    case LimitScenario::position:
      return "position";
    case LimitScenario::velocity:
      return "velocity";
  }
  return "unknown";
}

struct InstanceOptions {
  OcpConfig config;
  LimitScenario limits = LimitScenario::none;
  // when >= 0, the path is turned rigidly about its start so that its first
  // normal is at most this far (rad) from the tool axis at q0, as on a real
  // surface; when < 0 its normals point anywhere (test_ocp.cpp's instances)
  double max_normal_tilt = -1.0;
};

struct RandomInstance {
  Ocp ocp;
  OcpInput input;
  Eigen::VectorXd mu;  // a random guess, |entries| <= 3 rad/s^2
};

// the Panda with its velocity limits scaled by factor
inline RobotModel panda_model_with_velocity_scale(double factor) {
  LimitOverrides overrides;
  overrides.qd_max = panda_model().qd_max() * factor;
  return RobotModel::from_urdf_file(panda_urdf_path(), "panda_link0", "panda_tool", overrides);
}

// joints with at least one pressed: +1 towards q_max, -1 towards q_min, 0 free
inline Eigen::VectorXi pressed_joints(std::mt19937& rng, int dof) {
  Eigen::VectorXi side = Eigen::VectorXi::Zero(dof);
  std::uniform_int_distribution<int> pick(-1, 1);
  while ((side.array() == 0).all()) {
    for (int j = 0; j < dof; ++j) side(j) = pick(rng);
  }
  return side;
}

// path turned about its first point so that its first normal is within
// max_tilt of axis
inline Path tilted_towards(std::mt19937& rng, const Path& path, const Eigen::Vector3d& axis,
                           double max_tilt) {
  const Eigen::Vector3d side = (random_unit(rng).cross(axis)).normalized();
  const Eigen::Vector3d target = Eigen::AngleAxisd(uniform(rng, 0.0, max_tilt), side) * axis;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(path.normal(0), target).toRotationMatrix();
  const Eigen::Vector3d origin = path.point(0);
  Eigen::Matrix3Xd points = R * (path.points().colwise() - origin);
  points.colwise() += origin;
  return Path(points, R * path.normals());
}

// With the default options the random sequence is the one test_ocp.cpp has
// always drawn, so its instances do not change. Even seeds take the K_hat
// Algorithm 1 gives for mu, odd seeds a random non-decreasing one.
inline RandomInstance random_instance(unsigned seed, const InstanceOptions& options) {
  const LimitScenario scenario = options.limits;
  std::mt19937 rng(seed);
  RobotModel model =
      scenario == LimitScenario::velocity ? panda_model_with_velocity_scale(0.15) : panda_model();
  const int n = model.dof();
  Eigen::VectorXd q0 = random_configuration(model, rng);
  Eigen::VectorXi side = Eigen::VectorXi::Zero(n);
  if (scenario == LimitScenario::position) {
    side = pressed_joints(rng, n);
    for (int j = 0; j < n; ++j) {
      const double gap = uniform(rng, 0.0, 3e-3);
      if (side(j) > 0) q0(j) = model.q_max()(j) - gap;
      if (side(j) < 0) q0(j) = model.q_min()(j) + gap;
    }
  }
  Kinematics kin(n);
  forward_kinematics(model, q0, kin);
  const Eigen::Vector3d start = kin.p + 3e-3 * random_unit(rng);
  Path path = random_curved_path(rng, start, 25, 1e-3, 0.2);
  if (options.max_normal_tilt >= 0)
    path = tilted_towards(rng, path, kin.n, options.max_normal_tilt);
  Ocp ocp(std::move(model), std::move(path), options.config);

  OcpInput in(ocp.dof(), ocp.horizon());
  in.q0 = q0;
  for (int j = 0; j < n; ++j) {
    in.qd0(j) = uniform(rng, -0.5, 0.5);
    in.u0(j) = uniform(rng, -2, 2);
  }
  if (scenario == LimitScenario::position) {
    // moving towards the limit: it must brake within the horizon
    for (int j = 0; j < n; ++j) {
      if (side(j) != 0) in.qd0(j) = side(j) * uniform(rng, 0.05, 0.6);
    }
  } else if (scenario == LimitScenario::velocity) {
    // close to the shrunk limit, accelerating past it
    for (int j = 0; j < n; ++j) {
      const double s = uniform(rng, -1, 1) < 0 ? -1.0 : 1.0;
      in.qd0(j) = s * uniform(rng, 0.7, 1.0) * ocp.model().qd_max()(j);
      in.u0(j) = s * uniform(rng, 2, 10);
    }
  }
  Eigen::VectorXd mu(ocp.num_variables());
  for (int v = 0; v < mu.size(); ++v) mu(v) = uniform(rng, -3, 3);

  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  if (seed % 2 == 0) {
    ocp.update_segments(in, mu, ws);
  } else {
    int k = std::uniform_int_distribution<int>(0, 5)(rng);
    for (int i = 0; i < ocp.horizon(); ++i) {
      k = std::min(k + std::uniform_int_distribution<int>(0, 2)(rng), ocp.path().last_segment());
      in.k_hat(i) = k;
    }
  }
  return {std::move(ocp), std::move(in), std::move(mu)};
}

inline RandomInstance random_instance(unsigned seed, const OcpConfig& config = {}) {
  InstanceOptions options;
  options.config = config;
  return random_instance(seed, options);
}

}  // namespace ppfc::test
