#pragma once

// Bringing the tool to the path before the PPFC takes over (not in the
// paper, which starts at the layer height). A resolved-rate Cartesian loop
// keeps the tool on the line through p_d,0 along n_d,0 and turns its axis to
// n_d,0, while the external controller (Fig. 4 (d)) sets the speed along the
// axis, so the layer-height controller brings the nozzle down to h_d exactly
// as it will hold it while printing:
//
//   qd = J^+ [k_p (I - n n^T)(p_d,0 - p); k_r n x n_d,0] + qd_ec,
//
// scaled down as a whole where a joint would exceed a fraction of its
// velocity limit, and clipped per joint so that no joint passes its position
// limit within one control period (as the PPFC's safety layer does). The correction is orthogonal
// to n, so it never fights the external controller. Like PathFollowingController::update, step()
// does not allocate and does not throw.

#include <memory>

#include "ppfc/external_controller.hpp"
#include "ppfc/robot_model.hpp"

namespace ppfc {

struct ApproachGains {
  double k_p = 5.0;                // lateral position gain, 1/s
  double k_r = 5.0;                // axis alignment gain, 1/s
  double max_linear_speed = 0.02;  // |lateral correction| cap, m/s
  double velocity_fraction = 0.5;  // of qd_max that no joint exceeds
  double dt = 0.01;                // s, the control period: no joint passes its limit in one
};

struct ApproachResult {
  explicit ApproachResult(int dof);
  Eigen::VectorXd qd_command;
  double lateral_error = 0.0;  // m, distance from the approach line
  double axis_error = 0.0;     // rad, angle between n and n_d,0
  double axial_speed = 0.0;    // m/s, from the external controller
  bool command_limited = false;
};

class ApproachController {
 public:
  // point and normal: p_d,0 and n_d,0 (unit; throws ppfc::Error otherwise)
  ApproachController(RobotModel model, const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                     std::unique_ptr<ExternalController> external, ApproachGains gains = {});

  const ApproachResult& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const SensorReading& reading) noexcept;

  const Kinematics& kinematics() const { return kin_; }
  const ApproachGains& gains() const { return gains_; }

 private:
  const RobotModel model_;
  const Eigen::Vector3d point_, normal_;
  const ApproachGains gains_;
  std::unique_ptr<ExternalController> external_;
  Kinematics kin_;
  Eigen::VectorXd qd_ec_;
  ApproachResult result_;
};

}  // namespace ppfc
