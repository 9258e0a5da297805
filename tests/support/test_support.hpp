#pragma once

// Shared helpers for the tests: the Panda model, seeded random instances and
// one comparison that says which entry broke and with which seed.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "ppfc/ocp.hpp"
#include "ppfc/path.hpp"
#include "ppfc/robot_model.hpp"

namespace ppfc::test {

inline std::string panda_urdf_path() {
  return std::string(PPFC_SOURCE_DIR) + "/assets/panda/panda_printhead.urdf";
}

inline RobotModel panda_model() {
  return RobotModel::from_urdf_file(panda_urdf_path(), "panda_link0", "panda_tool");
}

// a nominal, comfortable Panda configuration with the tool pointing down
inline Eigen::VectorXd panda_ready_pose() {
  Eigen::VectorXd q(7);
  q << 0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4;
  return q;
}

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d v(normal(rng), normal(rng), normal(rng));
  return v.normalized();
}

// uniform within [q_min + margin, q_max - margin]
inline Eigen::VectorXd random_configuration(const RobotModel& m, std::mt19937& rng,
                                            double margin = 0.05) {
  Eigen::VectorXd q(m.dof());
  for (int j = 0; j < m.dof(); ++j)
    q(j) = uniform(rng, m.q_min()(j) + margin, m.q_max()(j) - margin);
  return q;
}

// A smooth random curve starting at start: the direction turns a little per
// point and the normals, kept perpendicular to it, roll and pitch by up to
// max_turn radians per point, so they curve along the path.
inline Path random_curved_path(std::mt19937& rng, const Eigen::Vector3d& start, int points,
                               double spacing, double max_turn = 0.1) {
  Eigen::Matrix3Xd p(3, points), n(3, points);
  Eigen::Vector3d dir = random_unit(rng);
  Eigen::Vector3d normal = (random_unit(rng) - dir * dir.dot(random_unit(rng))).normalized();
  normal = (normal - dir * dir.dot(normal)).normalized();
  Eigen::Vector3d x = start;
  for (int k = 0; k < points; ++k) {
    p.col(k) = x;
    n.col(k) = normal;
    const Eigen::Vector3d axis = random_unit(rng);
    const Eigen::AngleAxisd turn(uniform(rng, 0.0, max_turn), axis);
    dir = (turn * dir).normalized();
    normal = turn * normal;
    normal = (normal - dir * dir.dot(normal)).normalized();
    x += spacing * dir;
  }
  return Path(p, n);
}

// entry-wise |a - b| <= rel * max(|a|, |b|) + abs, naming the first entry that fails
inline ::testing::AssertionResult near_relative(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                                const Eigen::Ref<const Eigen::MatrixXd>& b,
                                                double rel, double abs,
                                                const std::string& context = "") {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << context << ": sizes differ";
  }
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::Index r = 0; r < a.rows(); ++r) {
      const double x = a(r, c), y = b(r, c);
      const double tol = rel * std::max(std::abs(x), std::abs(y)) + abs;
      if (!(std::abs(x - y) <= tol)) {
        std::ostringstream s;
        s.precision(17);
        s << context << ": entry (" << r << ", " << c << ") differs: " << x << " vs " << y
          << " (|diff| " << std::abs(x - y) << " > tol " << tol << ")";
        return ::testing::AssertionFailure() << s.str();
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace ppfc::test
