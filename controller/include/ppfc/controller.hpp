#pragma once

// The interface the library's path controllers share (the paper's PPFC,
// PathFollowingController, and the CLIK baseline, ClikController), as
// Ruckig's update(input, output): the caller fills a ControlInput with what
// the robot measured and reads a ControlOutput it owns. What a controller
// carries from one control period to the next (the previous input u_0 of
// the OCP, the segment Algorithm 1 starts from, the warm start, the
// reference's progress) it keeps itself; nothing in the output has to be
// handed back.
//
//   ppfc::ControlInput in(7);
//   ppfc::ControlOutput out(7);
//   for (;;) {                        // every control period
//     in.q = ...; in.qd = ...; in.reading = {gap, gap_valid};
//     controller.update(in, out);     // never allocates, never throws
//     send(out.qd_command);
//     if (out.status == ppfc::StepStatus::path_complete) break;
//   }

#include <Eigen/Core>

#include "ppfc/external_controller.hpp"
#include "ppfc/path.hpp"
#include "ppfc/sqp_solver.hpp"

namespace ppfc {

enum class StepStatus {
  ok,             // mu* applied (solver converged or hit a cap with an improved, feasible mu)
  fallback,       // solver failed: the previous solution, shifted and projected onto (14b,c)
  stopped,        // nothing feasible: the PPFC part commands zero joint velocity
  path_complete,  // the tool passed the end of the path: only the external controller acts
};
const char* to_string(StepStatus status);

// what the robot measured at the start of a control period
struct ControlInput {
  explicit ControlInput(int dof);
  Eigen::VectorXd q;      // joint positions, rad
  Eigen::VectorXd qd;     // joint velocities, rad/s
  SensorReading reading;  // the latest reading of Fig. 4 (d)'s feedback signal
};

// what a control period gives back; sized once for the arm (ControlOutput(dof))
struct ControlOutput {
  explicit ControlOutput(int dof);
  Eigen::VectorXd qd_command;  // sent to the joint velocity interface: qd_f + qd_ec
  Eigen::VectorXd qd_ppfc;     // (c): projected so that n^T J_p qd_f = 0
  Eigen::VectorXd qd_ec;       // (d)
  Eigen::VectorXd u;           // u_fb = u_1 of mu* (zero for CLIK)
  StepStatus status = StepStatus::ok;
  SolveStats solve;              // the OCP's solve (zero for CLIK and once the path is complete)
  SegmentLocation location;      // Algorithm 1 for the measured tool position
  double axial_speed = 0.0;      // m/s, from the external controller
  bool command_limited = false;  // the safety layer scaled or clipped the command
};

class Controller {
 public:
  virtual ~Controller() = default;

  // one control period from the measured state; fills every field of out
  virtual StepStatus update(const ControlInput& in, ControlOutput& out) noexcept = 0;

  // start over at the path's start, as if newly constructed
  virtual void reset() noexcept = 0;

  virtual const Path& path() const = 0;
  virtual int dof() const = 0;
};

}  // namespace ppfc
