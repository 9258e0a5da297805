#pragma once

// The first phase of a run (not in the paper, which starts at the layer
// height): the approach controller holds the tool on the line over p_d,0
// with its axis along n_d,0 while the layer-height controller brings the gap
// to h_d. It is over when the gap has held near h_d, with the tool on the
// line, for a number of readings, and failed when that takes too long.

#include <Eigen/Core>

#include "metrics/trace.hpp"
#include "ppfc/approach_controller.hpp"
#include "ppfc/path.hpp"
#include "ppfc/robot_model.hpp"
#include "run/encoders.hpp"

namespace ppfc::app {

struct World;

// How near the line over p_d,0 the tool must be, as the controller reads it,
// to count as on it: 20 um off the line and 0.1 deg off n_d,0, or four
// standard deviations of the error that the encoders alone put into the
// pose read, where that is more. Each joint reads its angle with white noise
// of variance noise^2 + resolution^2 / 12 (encoder.*, run/encoders.hpp), so
// the tool's offset across the line has the covariance
// s^2 P J_p J_p^T P (P = I - n n^T, n = n_d,0) and its axis turns by
// s^2 [n]x J_r J_r^T [n]x^T, J at q; the standard deviation is the root of
// the trace. A reading of a 2-D Gaussian lies beyond four of them with
// probability at most exp(-8) = 3.4e-4, so the approach's 20 readings in a
// row hold with 99 % from the noise alone.
struct SettleTolerances {
  double lateral = 0.0;  // m
  double axis = 0.0;     // rad
};
SettleTolerances settle_tolerances(const RobotModel& model,
                                   const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Vector3d& normal, const EncoderConfig& encoder);

class ApproachPhase {
 public:
  explicit ApproachPhase(const World& w);

  // the command for this control step; fills the row's status and lambda
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& p,
                              const SensorReading& reading, TraceRow& row);
  // after step: has the gap settled, with this reading? (a lost or NaN
  // reading neither counts nor resets the count)
  bool settled(const SensorReading& reading);
  bool timed_out(double t) const;

 private:
  const Path& path_;
  const double target_;
  const SettleTolerances tolerances_;  // at the start, over point 0
  ApproachController controller_;
  bool aligned_ = false;
  int settled_readings_ = 0;
};

}  // namespace ppfc::app
