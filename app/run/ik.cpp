#include "run/ik.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ppfc/joint_command.hpp"

namespace ppfc::app {

IkResult solve_tool_ik(const RobotModel& model, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                       const Eigen::VectorXd& q_seed, int max_iterations) {
  const int dof = model.dof();
  Kinematics kin(dof);
  IkResult out;
  out.q = q_seed;
  Eigen::Matrix<double, 6, Eigen::Dynamic> task(6, dof);
  Eigen::Matrix<double, 6, 1> error;
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    forward_kinematics(model, out.q, kin);
    // residual: position, and the axis as n_target x n (zero when aligned)
    error.head<3>() = p - kin.p;
    error.tail<3>() = kin.n.cross(n);
    out.position_error = error.head<3>().norm();
    out.axis_error = std::asin(std::min(1.0, error.tail<3>().norm()));
    if (kin.n.dot(n) < 0) out.axis_error = M_PI - out.axis_error;
    if (out.position_error < 1e-10 && out.axis_error < 1e-10) {
      out.converged = true;
      break;
    }
    // the axis turns with omega x n: the rotation that closes n -> n_target is
    // omega = n x n_target, whose rate is J_r qd
    task.topRows<3>() = kin.J.topRows<3>();
    task.bottomRows<3>() = kin.J.bottomRows<3>();
    const double lambda2 = 1e-6;
    const Eigen::MatrixXd pinv =
        task.transpose() *
        damped_gram(task, lambda2).solve(Eigen::Matrix<double, 6, 6>::Identity());
    Eigen::VectorXd step = pinv * error;
    // far from the target the redundancy pulls towards the seed; close to it
    // the pull stops, so the last iterations are plain Gauss-Newton steps and
    // converge quadratically instead of trading task error for posture
    if (out.position_error > 1e-4 || out.axis_error > 1e-4) {
      const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(dof, dof) - pinv * task;
      step += 0.1 * null * (q_seed - out.q);
    }
    // at most 0.2 rad per iteration, inside the limits
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    out.q = (out.q + step).cwiseMax(model.q_min()).cwiseMin(model.q_max());
  }
  return out;
}

}  // namespace ppfc::app
