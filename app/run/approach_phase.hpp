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

namespace ppfc::app {

struct World;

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
  ApproachController controller_;
  bool aligned_ = false;
  int settled_readings_ = 0;
};

}  // namespace ppfc::app
