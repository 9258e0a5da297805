#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <string>
#include <vector>

namespace ppfc::app {

// One control step of a run, as written to trace.csv (SI units, robot base frame).
struct TraceRow {
  double t = 0.0;
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Matrix<double, 7, 1> qd = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // tool position (forward kinematics)
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // tool axis
  int k_hat = 0;                                // Algorithm 1 for p
  double lambda = 0.0;
  double h_measured = 0.0;  // m, the rangefinder's reading as the controller got it; NaN if invalid
  double h_true = 0.0;      // m, the true gap along the tool axis; NaN without a hit
  bool extruding = false;
  double solve_us = 0.0;    // 0 when no OCP was solved
  std::string status;       // the step's status, and any events after a '|'
};

// the header, exactly: t,q1..q7,qd1..qd7,px,py,pz,nx,ny,nz,k_hat,lambda,h_measured,h_true,
// extruding,solve_us,status
std::string trace_header();
void write_trace_row(std::ostream& out, const TraceRow& row);

// reads a trace.csv written by write_trace_row; throws ppfc::Error naming the line
std::vector<TraceRow> read_trace(const std::string& file);

// path.csv: x,y,z,nx,ny,nz
void write_path_csv(std::ostream& out, const Eigen::Matrix3Xd& points,
                    const Eigen::Matrix3Xd& normals);
void read_path_csv(const std::string& file, Eigen::Matrix3Xd& points, Eigen::Matrix3Xd& normals);

}  // namespace ppfc::app
