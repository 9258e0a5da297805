#pragma once

// What every control step of a run leaves behind: its trace row (written to
// the run folder's trace.csv as the run goes, so a run cut short keeps what
// it did), the bead point where the nozzle axis meets the true skin while
// extruding, and the acceleration-limit exceedances seen between control
// instants, which it counts.

#include <Eigen/Core>
#include <vector>

#include "folder/run_folder.hpp"
#include "metrics/trace.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/robot_model.hpp"
#include "run/truth.hpp"

namespace ppfc::app {

// at a control instant, besides the controller's view: the true nozzle on
// the skin as it is now, the plant's nozzle, where the robot believes it is,
// and how far the skin has moved
struct Sight {
  NozzleTruth nozzle;
  Eigen::Vector3d nozzle_position = Eigen::Vector3d::Zero();  // base frame
  Eigen::Vector3d belief = Eigen::Vector3d::Zero();           // TraceRow::belief
  Eigen::Vector3d skin_offset = Eigen::Vector3d::Zero();
  double gap = 0.0;  // the gap the controller's kinematics give (TraceRow::h_true)
};

class StepRecorder {
 public:
  // folder null: nothing written; otherwise each row is appended to its
  // trace.csv. acceleration_limits may be empty.
  StepRecorder(RunFolderWriter* folder, Eigen::VectorXd acceleration_limits, double dt);

  // a row with the state, the tool pose, the gaps and what the plant saw;
  // the phase fills in the rest
  TraceRow start_row(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd, const Kinematics& kin,
                     const SensorReading& reading, const Sight& sight) const;
  // records a finished row (the sensor's events added), and its bead point
  // while extruding from the true nozzle
  void record(TraceRow row, const SensorReading& reading, const NozzleTruth& nozzle);
  // closes trace.csv
  void finish();
  // each bead point's volume per mm, from its row's (per_row: one per trace row)
  void set_volumes(const std::vector<double>& per_row);

  const std::vector<TraceRow>& trace() const { return trace_; }
  std::vector<DepositPoint>& deposit() { return deposit_; }
  const std::vector<DepositPoint>& deposit() const { return deposit_; }
  // control steps at which a joint's velocity changed faster than its
  // acceleration limit allows, joint by joint
  int acceleration_exceedances() const { return acceleration_exceedances_; }

 private:
  RunFolderWriter* folder_;
  Eigen::VectorXd acceleration_limits_, qd_previous_;
  double dt_;
  std::vector<TraceRow> trace_;
  std::vector<DepositPoint> deposit_;
  int acceleration_exceedances_ = 0;
};

}  // namespace ppfc::app
