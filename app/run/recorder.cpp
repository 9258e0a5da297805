#include "run/recorder.hpp"

#include <cmath>

namespace ppfc::app {

namespace {

// the rows that leave a bead point
bool deposits(const TraceRow& row) { return row.extruding && std::isfinite(row.h_true); }

}  // namespace

StepRecorder::StepRecorder(const std::string& out_dir, int dof, Eigen::VectorXd acceleration_limits,
                           double dt)
    : acceleration_limits_(std::move(acceleration_limits)), dt_(dt) {
  if (!out_dir.empty()) {
    lock_ = std::make_unique<FolderLock>(out_dir);
    file_ = std::make_unique<std::ofstream>(out_dir + "/trace.csv");
    *file_ << trace_header(dof) << "\n";
  }
}

TraceRow StepRecorder::start_row(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd, const Kinematics& kin,
                                 const SensorReading& reading, double gap) const {
  TraceRow row;
  row.t = t;
  row.q = q;
  row.qd = qd;
  row.p = kin.p;
  row.n = kin.n;
  row.h_measured = reading.valid ? reading.value : std::nan("");  // NaN from a faulty sensor too
  row.h_true = gap;
  return row;
}

void StepRecorder::record(TraceRow row, const SensorReading& reading, const Kinematics& kin,
                          RunMetrics& m) {
  if (!reading.valid) row.status.events |= kSensorInvalid;
  if (reading.valid && !std::isfinite(reading.value)) row.status.events |= kSensorNan;
  if (file_) write_trace_row(*file_, row);
  if (deposits(row)) {
    deposit_.push_back({row.t, kin.p + row.h_true * kin.n, row.h_true});
  }
  // acceleration limits, at the control rate (when the model has them)
  if (!trace_.empty() && acceleration_limits_.size() == row.qd.size()) {
    for (Eigen::Index j = 0; j < row.qd.size(); ++j) {
      if (std::abs(row.qd(j) - qd_previous_(j)) / dt_ > acceleration_limits_(j)) {
        ++m.acceleration_limit_exceedances;
      }
    }
  }
  qd_previous_ = row.qd;
  trace_.push_back(std::move(row));
}

void StepRecorder::finish() { file_.reset(); }

void StepRecorder::set_volumes(const std::vector<double>& per_row) {
  std::size_t d = 0;
  for (std::size_t i = 0; i < trace_.size() && i < per_row.size(); ++i) {
    if (deposits(trace_[i]) && d < deposit_.size()) deposit_[d++].volume_per_mm = per_row[i];
  }
}

}  // namespace ppfc::app
