#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace urdf {
class Joint;
}

namespace ppfc {

// Optional replacements for the limits read from the URDF.
struct LimitOverrides {
  std::optional<Eigen::VectorXd> q_min;
  std::optional<Eigen::VectorXd> q_max;
  std::optional<Eigen::VectorXd> qd_max;
  // shrinks [q_min, q_max] by this much on both sides (Franka keeps 1e-3 rad)
  double position_margin = 0.0;
};

struct Kinematics;

// A serial chain of revolute joints between a base link and a tool frame,
// read once from a URDF and never changed afterwards (Pinocchio's Model).
class RobotModel {
 public:
  // Throws ppfc::Error naming the file, the element and what was wrong.
  static RobotModel from_urdf_file(const std::string& path, const std::string& base_link,
                                   const std::string& tool_link,
                                   const LimitOverrides& overrides = {});
  static RobotModel from_urdf_string(const std::string& xml, const std::string& base_link,
                                     const std::string& tool_link,
                                     const LimitOverrides& overrides = {},
                                     const std::string& source_name = "<string>");

  int dof() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const Eigen::VectorXd& q_min() const { return q_min_; }
  const Eigen::VectorXd& q_max() const { return q_max_; }
  const Eigen::VectorXd& qd_max() const { return qd_max_; }

  // fixed transform from the frame of joint i-1 (or the base) to joint i,
  // and joint i's unit axis in its own frame
  const std::vector<Eigen::Isometry3d>& joint_offsets() const { return joint_offsets_; }
  const std::vector<Eigen::Vector3d>& joint_axes() const { return joint_axes_; }
  // fixed transform from the last joint's frame to the tool frame
  const Eigen::Isometry3d& tool_offset() const { return tool_offset_; }

 private:
  std::vector<std::string> joint_names_;
  std::vector<Eigen::Isometry3d> joint_offsets_;
  std::vector<Eigen::Vector3d> joint_axes_;
  Eigen::Isometry3d tool_offset_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_min_, q_max_, qd_max_;

  // the same chain with every joint frame turned so that its axis is z,
  // which is all forward_kinematics reads
  std::vector<Eigen::Matrix3d> stage_rotations_;
  std::vector<Eigen::Vector3d> stage_translations_;
  Eigen::Matrix3d tool_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tool_translation_ = Eigen::Vector3d::Zero();

  friend void forward_kinematics(const RobotModel& model,
                                 const Eigen::Ref<const Eigen::VectorXd>& q, Kinematics& kin);

  // the steps of from_urdf_string
  struct ChainLimits;
  void add_joints(const std::vector<std::shared_ptr<const urdf::Joint>>& chain,
                  const std::string& source, ChainLimits& limits);
  void turn_frames_onto_axes();
  void set_limits(const ChainLimits& limits, const LimitOverrides& overrides,
                  const std::string& source);
};

// Results and scratch of one kinematics evaluation, sized once for a model
// (Pinocchio's Data). forward_kinematics only writes into it.
struct Kinematics {
  explicit Kinematics(int dof);

  Eigen::Vector3d p;                           // tool position, base frame
  Eigen::Matrix3d R;                           // tool orientation, base frame
  Eigen::Vector3d n;                           // tool axis: R's z column
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;  // geometric Jacobian [J_p; J_r]
  Eigen::Matrix3Xd joint_axes;                 // z_j in the base frame
  Eigen::Matrix3Xd joint_origins;              // o_j in the base frame
};

// p, R, n, J and the joint frames at q.
void forward_kinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        Kinematics& kin);

// (19b): out.col(l) = sum_j (d j_{p,j} / d q_l) qd_j, with
// d j_{p,j}/d q_l = j_{r,l} x j_{p,j} if j >= l, and j_{r,j} x j_{p,l} if j < l.
// Needs kin from forward_kinematics at the same q.
void position_jacobian_derivative(const Kinematics& kin,
                                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  Eigen::Ref<Eigen::Matrix3Xd> out);

}  // namespace ppfc
