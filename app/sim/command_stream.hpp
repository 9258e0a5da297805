#pragma once

// The command side of the robot's joint velocity interface, one sample per
// physics step (1 kHz, as Franka's interface takes them):
//
// 1. interpolation: each controller command (every 10 ms) is reached by a
//    linear ramp from the previous one over one command period, so the
//    robot is asked for constant joint accelerations, which is what the
//    PPFC's model (1) assumes;
// 2. rate limiting, as libfranka's limiter does before a sample is sent:
//    against the last sample sent and its acceleration, the jerk, the
//    acceleration and the velocity stay within the Panda's limits, and the
//    acceleration is held low enough that the velocity can still be stopped
//    at its limit with that jerk. The robot refuses samples that jump; these
//    never do;
// 3. latency: the robot acts on the sample sent `latency` seconds earlier
//    (linear interpolation between samples for a fraction of a step).

#include <Eigen/Core>
#include <vector>

namespace ppfc::app {

struct CommandStreamConfig {
  double dt = 1e-3;              // s, one sample per physics step
  double command_period = 1e-2;  // s, each controller command ramps in over this
  double latency = 0.0;          // s, from a sample's sending to the robot acting on it
  // per joint, rad/s, rad/s^2, rad/s^3; all empty: no rate limiting
  Eigen::VectorXd velocity_limit, acceleration_limit, jerk_limit;
};

class CommandStream {
 public:
  // throws ppfc::Error on a non-positive period, a negative latency or
  // limits of mixed sizes
  CommandStream(int dof, CommandStreamConfig config);

  const CommandStreamConfig& config() const { return config_; }

  // everything at rest: zero velocity and acceleration, the delay line full of zeros
  void reset();
  // the next controller command: the samples ramp from the previous one to it
  void set_command(const Eigen::Ref<const Eigen::VectorXd>& qd_cmd);
  // sends the next sample; returns the one the robot acts on now (latency ago)
  const Eigen::VectorXd& next();

  const Eigen::VectorXd& command() const { return target_; }  // the controller's
  const Eigen::VectorXd& sent() const { return sent_; }       // after the limiter
  const Eigen::VectorXd& received() const { return received_; }
  // joint-samples in which the limiter changed the interpolated command
  long limited_samples() const { return limited_; }

 private:
  void limit(const Eigen::VectorXd& wanted);

  CommandStreamConfig config_;
  int ramp_samples_ = 1;
  int ramp_left_ = 0;
  Eigen::VectorXd ramp_start_, target_, wanted_, sent_, accel_, received_;
  std::vector<Eigen::VectorXd> history_;  // ring buffer of sent samples
  std::size_t newest_ = 0;
  double delay_samples_ = 0.0;
  long limited_ = 0;
};

}  // namespace ppfc::app
