#pragma once

#include <Eigen/Core>
#include <memory>

#include "ppfc/external_controller.hpp"
#include "ppfc/ocp.hpp"
#include "ppfc/sqp_solver.hpp"

namespace ppfc {

enum class StepStatus {
  ok,             // mu* applied (solver converged or hit a cap with an improved, feasible mu)
  fallback,       // solver failed: the previous solution, shifted and projected onto (14b,c)
  stopped,        // nothing feasible: the PPFC part commands zero joint velocity
  path_complete,  // the tool passed the end of the path: only the external controller acts
};
const char* to_string(StepStatus status);

// where block (b) integrates u_1 from
enum class IntegrationBase {
  measured_velocity,  // qd'_f = qd_0 + dt u_1: the model's qd_1 (1) from the measured state
  previous_command,   // qd'_f = previous qd_f + dt u_1: an integrator of the PPFC's own command
};

// the previous input u_0 that the next OCP's k_du term (4) compares u_1 with;
// the paper calls it the previous input and leaves open which one
enum class PreviousInput {
  applied,    // the acceleration (b) and (c) applied: (qd_f - base) / dt, base as integrated from
  optimizer,  // u_1 of mu*, as the OCP returned it (before (c) removed the motion along n)
  commanded,  // the whole command's acceleration from the measured state, (d) included
};

// how (c) removes the planned motion along the tool axis n
enum class Projection {
  joint,  // the paper's: qd_f minus its component along a = J_p^T n (in joint space)
  task,   // PPFC+: minus the joint velocity of a pure translation n (n^T J_p qd_f), so the
          // other five twist components stay as planned
};

struct ControllerConfig {
  OcpConfig ocp;
  SolverOptions solver;
  IntegrationBase integration = IntegrationBase::measured_velocity;
  PreviousInput previous_input = PreviousInput::applied;
  Projection projection = Projection::joint;
};

struct StepResult {
  explicit StepResult(int dof);
  Eigen::VectorXd qd_command;  // sent to the joint velocity interface: qd_f + qd_ec
  Eigen::VectorXd qd_ppfc;     // (c): projected so that n^T J_p qd_f = 0
  Eigen::VectorXd qd_ec;       // (d)
  Eigen::VectorXd u;           // u_fb = u_1 of mu*
  Eigen::VectorXd next_u0;     // the next call's u_prev, as ControllerConfig::previous_input says
  StepStatus status = StepStatus::ok;
  SolveStats solve;
  SegmentLocation location;      // Algorithm 1 for the measured tool position
  double axial_speed = 0.0;      // m/s, from the external controller
  bool command_limited = false;  // the safety layer scaled or clipped the command
};

// The overall control scheme of Fig. 4: (a) the PPFC, (b) integration,
// (c) projection, (d) the external controller. Configuration is fixed at
// construction; step() runs once per control period, never allocates and
// never throws.
class PathFollowingController {
 public:
  PathFollowingController(RobotModel model, Path path, ControllerConfig config,
                          std::unique_ptr<ExternalController> external);

  // start over at the path's first segment
  void reset();

  // measured q, qd, the previous input u0 (StepResult::next_u0 of the last
  // call, zero on the first) and the latest sensor reading
  const StepResult& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                         const Eigen::Ref<const Eigen::VectorXd>& u_prev,
                         const SensorReading& reading) noexcept;

  const Ocp& ocp() const { return ocp_; }
  const ControllerConfig& config() const { return config_; }
  const OcpInput& last_input() const { return input_; }
  // mu* of the last step, stage by stage, and the guess it started from
  const Eigen::VectorXd& solution() const { return mu_; }
  const Eigen::VectorXd& warm_start() const { return mu_shifted_; }
  const Kinematics& kinematics() const { return kin_; }

 private:
  void solve_and_integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                           const Eigen::Ref<const Eigen::VectorXd>& u_prev) noexcept;
  void shift_previous_solution();
  void limit_command(const Eigen::Ref<const Eigen::VectorXd>& q);
  void set_next_u0(const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept;
  void project_off_axis() noexcept;

  const ControllerConfig config_;
  const Ocp ocp_;
  std::unique_ptr<ExternalController> external_;
  SqpSolver solver_;
  OcpInput input_;
  Kinematics kin_;
  Eigen::VectorXd mu_, mu_shifted_, a_, base_, axial_;
  StepResult result_;
  int k0_ = 0;
};

}  // namespace ppfc
