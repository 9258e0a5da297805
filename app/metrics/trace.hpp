#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "ppfc/path_following_controller.hpp"

namespace ppfc::app {

// what a control step was: the approach, or the PPFC's step (ppfc::StepStatus)
enum class StepKind { approach, ok, fallback, stopped, path_complete };

// what happened in it, one bit each
enum StepEvent : std::uint32_t {
  kIterationLimit = 1u << 0,  // the solve hit an iteration cap (SolveStatus)
  kTimeLimit = 1u << 1,       // ... its wall-clock cap
  kStalled = 1u << 2,         // ... stopped at a kink of (7)
  kInfeasible = 1u << 3,      // ... found (14b,c) infeasible
  kFailed = 1u << 4,          // ... failed numerically
  kCommandLimited = 1u << 5,  // the safety layer scaled or clipped the command
  kSensorInvalid = 1u << 6,   // the rangefinder's reading was invalid
  kSensorNan = 1u << 7,       // it arrived as NaN, flagged valid
  kQpLimit = 1u << 8,         // the solve's QP hit its bound of iterations (rti, deadline)
};

struct TraceStatus {
  StepKind kind = StepKind::approach;
  std::uint32_t events = 0;
  bool has(StepEvent e) const { return (events & e) != 0; }
};

StepKind step_kind(StepStatus status);
// the event of a solve that did not converge; 0 when it converged
std::uint32_t solve_event(SolveStatus status);

// trace.csv's status column, the kind then its events after '|' in the
// order above: "ok|iteration_limit|command_limited"
std::string status_text(const TraceStatus& status);
// its inverse; throws ppfc::Error naming the word it does not know
TraceStatus parse_status(const std::string& text);

// One control step of a run, as written to trace.csv (SI units, robot base frame).
struct TraceRow {
  double t = 0.0;
  Eigen::VectorXd q, qd;                        // the joints, as many as the model has
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // tool position (forward kinematics)
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // tool axis
  int k_hat = 0;                                // Algorithm 1 for p
  double lambda = 0.0;
  double h_measured = 0.0;  // m, the rangefinder's reading as the controller got it; NaN if invalid
  double h_true = 0.0;      // m, the true gap along the tool axis; NaN without a hit
  bool extruding = false;
  double solve_us = 0.0;     // 0 when no OCP was solved
  double feedback_us = 0.0;  // the part of it after the measurement (all of it but in rti)
  TraceStatus status;
};

// the header for dof joints, exactly: t,q1..qn,qd1..qn,px,py,pz,nx,ny,nz,k_hat,lambda,
// h_measured,h_true,extruding,solve_us,feedback_us,status
std::string trace_header(int dof);
void write_trace_row(std::ostream& out, const TraceRow& row);

// reads a trace.csv written by write_trace_row (its header gives the joint
// count); throws ppfc::Error naming the line
std::vector<TraceRow> read_trace(const std::string& file);

// path.csv: x,y,z,nx,ny,nz
void write_path_csv(std::ostream& out, const Eigen::Matrix3Xd& points,
                    const Eigen::Matrix3Xd& normals);
void read_path_csv(const std::string& file, Eigen::Matrix3Xd& points, Eigen::Matrix3Xd& normals);

}  // namespace ppfc::app
