#pragma once

#include <Eigen/Core>
#include <cstdint>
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
  // the joints the controller read (measured: the encoders' angles of the
  // side elasticity.measured names, robot_error.joint_offset_rad removed),
  // as many as the model has
  Eigen::VectorXd q, qd;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // tool position (forward kinematics of q)
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // tool axis
  int k_hat = 0;                                // Algorithm 1 for p
  double lambda = 0.0;
  double h_measured = 0.0;  // m, the rangefinder's reading as the controller got it; NaN if invalid
  double h_true = 0.0;      // m, the true gap along the tool axis; NaN without a hit
  bool extruding = false;
  double solve_us = 0.0;     // 0 when no OCP was solved
  double feedback_us = 0.0;  // the part of it after the measurement (all of it but in rti)
  // the plant's own nozzle tip (MuJoCo's site), with its kinematic errors
  Eigen::Vector3d p_true = Eigen::Vector3d::Zero();
  // a robot that is not its own model: p less where its own view puts the
  // plant's nozzle (World::robot_view); 0 for a robot that is its own model
  Eigen::Vector3d belief = Eigen::Vector3d::Zero();
  // how far the skin has moved from its rest place (the patient's motion)
  Eigen::Vector3d skin_offset = Eigen::Vector3d::Zero();
  double progress = 0.0;  // 0 to 1: the path's length Algorithm 1 has reached so far
  TraceStatus status;
};

// Where the bead landed at one control step while extruding: the true
// nozzle's axis on the true skin, and the truth metrics' samples there
struct DepositPoint {
  double t = 0.0;
  // where the true nozzle's axis meets the true skin, in the skin's own
  // frame (the base frame's coordinates while the skin is at rest)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double gap = 0.0;  // true nozzle-to-skin distance along the axis, m (negative: inside)
  // mm^3 of bead per mm of path here (metrics/bead.hpp)
  double volume_per_mm = 0.0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // the true nozzle axis
  std::size_t row = 0;                              // its trace row
  // the bead's placement error along the skin and the true angle
  // (metrics/skin_metrics.hpp), the samples of bead_placement_*_mm and
  // true_angle_*_deg
  double placement_mm = 0.0, true_angle_deg = 0.0;
};

// the rows whose solve took longer than limit (s)
int solve_overruns(const std::vector<TraceRow>& trace, double limit);

// One printing control step as the robot-view metrics measure it
// (metrics.hpp): their samples, in the metrics' units
struct PrintedSample {
  std::size_t row = 0;  // its trace row
  double t = 0.0;
  // the tool position tracking measures, in the achievable tool path's
  // frame: p taken back by the skin's motion and the robot's own view
  // (belief), the path at rest (m, base frame)
  Eigen::Vector3d tracked = Eigen::Vector3d::Zero();
  double tracking_mm = 0.0;     // its distance to the achievable path (tracking_*)
  double arc_mm = 0.0;          // its place along the achievable path (backtrack_mm)
  double speed_mm_s = 0.0;      // along that path since the previous sample (speed_along_path_*)
  double path_arc_mm = 0.0;     // Algorithm 1's place along P_d (k_hat, lambda)
  double angle_deg = 0.0;       // tool axis against (7) (angle_*)
  double layer_error_mm = 0.0;  // h_true - h_d (layer_height_*); NaN without a hit
  // p registered onto the desired tool path (the ICP's inverse, Table II)
  // and its distance to it (position_*)
  Eigen::Vector3d registered = Eigen::Vector3d::Zero();
  double position_mm = 0.0;
};

}  // namespace ppfc::app
