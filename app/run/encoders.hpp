#pragma once

// The joint angles and velocities the controller reads, as a Panda's robot
// state gives them: the plant's angles (the side elasticity.measured names;
// a rigid joint has one) minus robot_error.joint_offset_rad, with seeded
// Gaussian noise (encoder.noise_std_rad) and quantised to
// encoder.resolution_rad, at every physics step (the robot's 1 kHz state).
// The velocity is the 1 kHz difference of those angles: libfranka's dq is
// the measured angle's time derivative, computed on the control box (a
// Franka maintainer in franka_ros issue 289; libfranka's low-pass filter
// acts on commands, not on the state). With no offset, noise or
// quantisation, and the plant's own side read, they are the plant's q and
// qd exactly.

#include <Eigen/Core>
#include <cstdint>

#include "common/random.hpp"

namespace ppfc::app {

// encoder.*: the angles' quantisation and noise, rad (0: exact)
struct EncoderConfig {
  double resolution = 0.0;
  double noise_std = 0.0;
};

class JointEncoders {
 public:
  JointEncoders(const EncoderConfig& encoder, Eigen::VectorXd offsets, double physics_step,
                std::uint64_t seed);

  // no offset, noise or quantisation: the controller reads the plant's own
  // angles and velocities (SimulatedRobot reads them then, not these)
  bool exact() const { return exact_; }

  // the angles of the side read, after a reset (the difference starts at
  // rest) or after a physics step
  void reset(const Eigen::VectorXd& angles);
  void sample(const Eigen::VectorXd& angles);

  // what the controller reads now
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& offsets() const { return offsets_; }

 private:
  void measure(const Eigen::VectorXd& angles);

  double resolution_, noise_;
  Eigen::VectorXd offsets_;
  double dt_;
  Random random_;
  bool exact_ = true;
  Eigen::VectorXd q_, qd_, previous_;
};

}  // namespace ppfc::app
