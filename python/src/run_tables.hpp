#pragma once

// A run's results as Python values: the metrics a dict generated from the
// metric list (metrics/metric_list.hpp), the record's fields (outcome, seed,
// scenario, hash) and each table a dict of numpy columns named as the run
// folder's CSV header names them. ppfc.Run (python/ppfc/__init__.py) turns
// the tables into structured arrays. A run in memory and a run folder read
// back go through the same typed rows and so the same conversion.

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <vector>

#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "run/recorder.hpp"

namespace ppfc::python {

// every metric by its name, of the list's type
pybind11::dict metrics_dict(const app::RunMetrics& m);

// trace.csv's columns (trace_header(dof)): t, q1..qn, qd1..qn, px, ..., status
pybind11::dict trace_table(const std::vector<app::TraceRow>& rows, int dof);

// path.csv's columns: x, y, z, nx, ny, nz
pybind11::dict path_table(const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals);

// deposit.csv's columns: t, x, y, z, gap, volume_per_mm_mm3
pybind11::dict deposit_table(const std::vector<app::DepositPoint>& deposit);

// {metrics, outcome, seed, scenario, scenario_hash, trace, path, deposit}
pybind11::dict run_dict(const app::RunMetrics& m, const std::vector<app::TraceRow>& trace, int dof,
                        const Eigen::Matrix3Xd& points, const Eigen::Matrix3Xd& normals,
                        const std::vector<app::DepositPoint>& deposit);

}  // namespace ppfc::python
