#pragma once

#include <Eigen/Core>
#include <memory>

#include "ppfc/controller.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/ocp.hpp"
#include "ppfc/sqp_solver.hpp"

namespace ppfc {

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

// The overall control scheme of Fig. 4: (a) the PPFC, (b) integration,
// (c) projection, (d) the external controller. Configuration is fixed at
// construction; update() runs once per control period, never allocates and
// never throws. The controller keeps the previous input u_0 of its OCP
// (ControllerConfig::previous_input says which), the segment Algorithm 1
// starts from and the warm start. A controller is a value that can be moved
// (into a std::vector, say), not copied (it owns its external controller):
// its OCP lives on the heap, so the solver's reference to it survives a move.
class PathFollowingController final : public Controller {
 public:
  PathFollowingController(RobotModel model, Path path, ControllerConfig config,
                          std::unique_ptr<ExternalController> external);
  PathFollowingController(PathFollowingController&&) = default;
  PathFollowingController& operator=(PathFollowingController&&) = default;

  // start over at the path's first segment, with u_0 = 0 and no warm start
  void reset() noexcept override;

  // (a)-(d) for the measured q, qd and the latest sensor reading:
  // feedback(), then prepare()
  StepStatus update(const ControlInput& in, ControlOutput& out) noexcept override;

  // update() in its two phases, for a caller that sends the command before
  // the next step's preparation. feedback(): the command from the
  // measurement (in SolveMode::rti, the prepared QP's step; the preparation
  // runs first, from the measurement, when none is ready: the first step,
  // after a fallback or a reset). prepare(): SolveMode::rti's preparation of
  // the next step, from the state the command predicts (x0 reaching qd_command
  // at a constant acceleration over the period); nothing in the other modes.
  StepStatus feedback(const ControlInput& in, ControlOutput& out) noexcept;
  void prepare() noexcept;

  const Path& path() const override { return ocp_->path(); }
  int dof() const override { return ocp_->dof(); }
  const Ocp& ocp() const { return *ocp_; }
  const ControllerConfig& config() const { return config_; }
  // the OCP the last update solved: its x0, u0, k0 and the segment sequence
  // of Algorithm 2's last inner problem
  const OcpInput& last_input() const { return solver_.problem(); }
  // the u_0 the next update's OCP compares u_1 with
  const Eigen::VectorXd& next_u0() const { return u0_; }
  // mu* of the last step, stage by stage, and the guess it started from
  const Eigen::VectorXd& solution() const { return mu_; }
  const Eigen::VectorXd& warm_start() const { return mu_shifted_; }
  const Kinematics& kinematics() const { return kin_; }

 private:
  void solve_and_integrate(const ControlInput& in, ControlOutput& out) noexcept;
  void solve(ControlOutput& out) noexcept;
  void fall_back(ControlOutput& out) noexcept;
  void predict_next(const ControlInput& in, const ControlOutput& out) noexcept;
  // rti: the preparation for x0 in `at` (located at `where`), timed
  void prepare_at(OcpInput& at, const SegmentLocation& where) noexcept;
  void shift_previous_solution();
  void limit_command(const Eigen::Ref<const Eigen::VectorXd>& q, ControlOutput& out) noexcept;
  void set_next_u0(const Eigen::Ref<const Eigen::VectorXd>& qd, const ControlOutput& out) noexcept;
  void project_off_axis() noexcept;

  ControllerConfig config_;
  std::unique_ptr<const Ocp> ocp_;  // never null; where solver_ refers to
  std::unique_ptr<ExternalController> external_;
  SqpSolver solver_;
  OcpInput input_;
  // rti: the next step's x0 as the command predicts it, and whether the
  // next prepare() is to prepare it; the last preparation's time, s
  OcpInput predicted_;
  bool predict_ = false;
  double preparation_s_ = 0.0;
  Kinematics kin_, kin_predicted_;
  // qd_f_: (c)'s joint velocity of the last step (ControlOutput::qd_ppfc),
  // which IntegrationBase::previous_command integrates from; u0_: the next
  // OCP's previous input
  Eigen::VectorXd mu_, mu_shifted_, a_, base_, axial_, qd_f_, u0_;
  int k0_ = 0;
};

}  // namespace ppfc
