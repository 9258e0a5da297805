#include "run/recorder.hpp"

#include <cmath>

namespace ppfc::app {

StepRecorder::StepRecorder(RunFolderWriter* folder, Eigen::VectorXd acceleration_limits, double dt)
    : folder_(folder), acceleration_limits_(std::move(acceleration_limits)), dt_(dt) {}

TraceRow StepRecorder::start_row(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd, const Kinematics& kin,
                                 const SensorReading& reading, const Sight& sight) const {
  TraceRow row;
  row.t = t;
  row.q = q;
  row.qd = qd;
  row.p = kin.p;
  row.n = kin.n;
  row.h_measured = reading.valid ? reading.value : std::nan("");  // NaN from a faulty sensor too
  row.h_true = sight.gap;
  row.p_true = sight.nozzle_position;
  row.belief = sight.belief;
  row.skin_offset = sight.skin_offset;
  return row;
}

void StepRecorder::record(TraceRow row, const SensorReading& reading, const NozzleTruth& nozzle) {
  if (!reading.valid) row.status.events |= kSensorInvalid;
  if (reading.valid && !std::isfinite(reading.value)) row.status.events |= kSensorNan;
  if (folder_) folder_->append(row);
  if (row.extruding && std::isfinite(nozzle.gap)) {
    DepositPoint d;
    d.t = row.t;
    d.point = nozzle.tip + nozzle.gap * nozzle.axis;
    d.gap = nozzle.gap;
    d.axis = nozzle.axis;
    d.row = trace_.size();
    deposit_.push_back(d);
  }
  // acceleration limits, at the control rate (when the model has them)
  if (!trace_.empty() && acceleration_limits_.size() == row.qd.size()) {
    for (Eigen::Index j = 0; j < row.qd.size(); ++j) {
      if (std::abs(row.qd(j) - qd_previous_(j)) / dt_ > acceleration_limits_(j)) {
        ++acceleration_exceedances_;
      }
    }
  }
  qd_previous_ = row.qd;
  trace_.push_back(std::move(row));
}

void StepRecorder::finish() {
  if (folder_) folder_->close_trace();
}

void StepRecorder::set_volumes(const std::vector<double>& per_row) {
  for (DepositPoint& d : deposit_) {
    if (d.row < per_row.size()) d.volume_per_mm = per_row[d.row];
  }
}

}  // namespace ppfc::app
