#pragma once

// A classical baseline for the PPFC: closed-loop inverse kinematics on a
// time-parameterised path, the controller a robotics engineer would write
// without the paper. The reference runs along the path at pdot_d (arc length
// s_r = pdot_d t, held while the tool trails it by more than max_lag); the
// four DoF the PPFC also owns are tracked with a feed-forward and a
// proportional correction:
//
//   translation across n:  B^T (pdot_d e + k_p (I - n_m n_m^T)(p_r - p)),
//   rotation across n:     B^T (pdot_d c_k r_k + k_r (n x n_r)),
//
// B a basis of the plane perpendicular to the tool axis n, p_r and n_r the
// reference point and the interpolated normal (7) at s_r, c_k r_k the rate
// at which (6)-(7) turn the normal along the segment, n_m the segment's
// plane normal (9) (so the gap along the normal is left to the external
// controller). A fifth row asks for the external controller's speed along
// n (Fig. 4 (d), the same layer-height law as the PPFC's), so that the null
// space holds only the rotation about n and the arm's redundancy; it
// centres the joints in their ranges. The same safety layer as the PPFC's
// (velocity scaling, position-limit clip) bounds the command.
// update() never allocates and never throws.

#include <Eigen/Core>
#include <memory>

#include "ppfc/controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path.hpp"
#include "ppfc/robot_model.hpp"

namespace ppfc {

struct ClikGains {
  double k_p = 10.0;       // position, 1/s
  double k_r = 10.0;       // axis, 1/s
  double k_c = 0.5;        // joint centring in the null space, 1/s
  double max_lag = 2e-3;   // m: the reference waits while the tool trails it by more
  double pd_dot = 6.0e-3;  // m/s
  double dt = 0.01;        // s
};

class ClikController final : public Controller {
 public:
  ClikController(RobotModel model, Path path, ClikGains gains,
                 std::unique_ptr<ExternalController> external);

  // the reference back at the path's start
  void reset() noexcept override;

  // from the measured q (qd unused: the task is kinematic) and the latest
  // reading; u and the solve stats of the output stay zero
  StepStatus update(const ControlInput& in, ControlOutput& out) noexcept override;

  const Path& path() const override { return path_; }
  int dof() const override { return model_.dof(); }
  const ClikGains& gains() const { return gains_; }
  // the reference's arc length along P_d, m
  double reference_arc() const { return s_ref_; }

 private:
  // p_r and n_r at arc length s (past the end: along the last segment)
  void reference(double s, Eigen::Vector3d& p, Eigen::Vector3d& n, int& k) const;
  void task_inverse(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

  RobotModel model_;
  Path path_;
  ClikGains gains_;
  std::unique_ptr<ExternalController> external_;
  Kinematics kin_;
  Eigen::Matrix<double, 5, Eigen::Dynamic> task_;
  Eigen::MatrixXd pinv_, null_;
  Eigen::VectorXd centre_;  // the middle of each joint's range
  Eigen::VectorXd offset_;  // q - centre_
  double s_ref_ = 0.0;
  int k0_ = 0;
};

}  // namespace ppfc
