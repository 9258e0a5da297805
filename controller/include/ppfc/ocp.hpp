#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ppfc/path.hpp"
#include "ppfc/robot_model.hpp"

namespace ppfc {

// Table I of the paper, SI units (pd_dot is 6 mm/s, docs/paper-notes.md).
struct CostGains {
  double k_u = 6.0e-2;
  double k_du = 1.0;
  double k_qd = 6.0;
  double k_d = 8.0e4;
  double k_a = 6.0e3;
  double k_v = 6.0e4;
  double pd_dot = 6.0e-3;  // m/s
};

// PPFC+ (docs/controllers.md): where the alignment term of (12) takes its
// desired normal n_{d,t}
enum class AlignmentNormal {
  predicted,  // (7) at the predicted tool position (the paper): the axis pulls on progress
  reference,  // (7) at the stage's reference progress s_0 + i dt pd_dot, fixed for the solve
};

struct OcpConfig {
  int horizon = 8;   // h_p
  double dt = 0.01;  // s
  CostGains gains;
  AlignmentNormal alignment = AlignmentNormal::predicted;
  // PPFC+: the last stage's cost (4), input terms aside, counts this many
  // times (1: the paper's, every stage alike)
  double terminal_weight = 1.0;
};

// What changes from one solve to the next: x0 = (q0, qd0), the previous
// input u0, the segment Algorithm 1 starts from, and the fixed segment
// sequence K_hat = {k_1, ..., k_hp} of Algorithm 2's inner problem.
struct OcpInput {
  explicit OcpInput(int dof, int horizon);
  Eigen::VectorXd q0, qd0, u0;
  int k0 = 0;
  Eigen::VectorXi k_hat;
  // 3 x h_p: n_{d,t} at each stage's reference progress, when the OCP's
  // alignment is AlignmentNormal::reference (Ocp::set_reference_normals)
  Eigen::Matrix3Xd n_ref;
};

// Scratch for evaluating the OCP, sized once for (n, h_p).
struct OcpWorkspace {
  OcpWorkspace(int dof, int horizon);
  Eigen::MatrixXd q, qd;        // n x h_p predicted states (2)
  std::vector<Kinematics> kin;  // one per stage
  // kin[i] is the forward kinematics, by the Ocp numbered kin_owner, at
  // kin_q.col(i): an evaluation whose predicted q_i has these bits reuses it
  // (a line search's accepted point, then Algorithm 1 and the gradient
  // there). Code that writes kin itself calls forget_kinematics().
  Eigen::MatrixXd kin_q;
  std::uint64_t kin_owner = 0;
  void forget_kinematics() { kin_owner = 0; }
  Eigen::Matrix3Xd djp;             // (19b) product
  Eigen::MatrixXd grad_q, grad_qd;  // n x h_p stage gradients
  Eigen::MatrixXd hess_stage;       // 2n x 2n stage Gauss-Newton block
  Eigen::MatrixXd state_stage;      // 2n x 2n: that block times the stage's x0 map
  Eigen::Matrix3Xd jac_align;       // 3 x n alignment residual Jacobian
  Eigen::RowVectorXd row_v;         // 1 x 2n velocity residual Jacobian
  Eigen::VectorXd jp_e, jp_m;       // J_p^T e_k and J_p^T n_{m,k}
  Eigen::VectorXd mu_perturbed;     // finite differences
};

// The OCP (3)-(14) for one robot and one path; built once, then const.
class Ocp {
 public:
  Ocp(RobotModel model, Path path, OcpConfig config);

  const RobotModel& model() const { return model_; }
  const Path& path() const { return path_; }
  const OcpConfig& config() const { return config_; }
  int dof() const { return model_.dof(); }
  int horizon() const { return config_.horizon; }
  int num_variables() const { return dof() * horizon(); }
  // rows of the constraint matrix: n h_p joint positions, then n h_p velocities
  int num_constraints() const { return 2 * num_variables(); }

  // (2): predicted q_i, qd_i (columns i-1) for mu = [u_1; ...; u_hp]
  void predict(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
               OcpWorkspace& ws) const;

  // (14b,c) as lower <= A mu <= upper: A is constant (it depends on dt, h_p
  // and n only); the bounds depend on x0
  const Eigen::MatrixXd& constraint_matrix() const { return constraint_matrix_; }
  void constraint_bounds(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> lower,
                         Eigen::Ref<Eigen::VectorXd> upper) const;

  // Algorithm 1 along the predicted tool positions for mu: stage i starts
  // from k_{i-1}, stage 1 from in.k0. Writes in.k_hat.
  void update_segments(OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                       OcpWorkspace& ws) const;

  // AlignmentNormal::reference: in.n_ref from the measured tool's place on
  // the path, stage i at arc length s_0 + i dt pd_dot (past the end: the
  // last point's normal)
  void set_reference_normals(OcpInput& in, const SegmentLocation& measured) const;

  // (3) for the fixed sequence in.k_hat
  double cost(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
              OcpWorkspace& ws) const;

  // (3) and its analytic gradient (16)-(21) with the corrections of docs/paper-notes.md;
  // when hessian is non-null, also the Gauss-Newton model of the Hessian
  // (exact for the quadratic terms), and when state_hessian is non-null too,
  // that model's derivative of the gradient by x0 = (q0, qd0), n h_p x 2n
  // (what a real-time iteration's feedback moves the gradient by)
  double cost_gradient(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                       OcpWorkspace& ws, Eigen::Ref<Eigen::VectorXd> gradient,
                       Eigen::MatrixXd* hessian = nullptr,
                       Eigen::MatrixXd* state_hessian = nullptr) const;

  // forward-difference gradient of (3), n h_p + 1 cost evaluations: what the
  // analytic gradient saves (Section V reports about 70 % of the solve time)
  double cost_gradient_fd(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                          OcpWorkspace& ws, Eigen::Ref<Eigen::VectorXd> gradient) const;

 private:
  // ws.kin[i] at ws.q.col(i) (0-based), unless it already holds it
  void stage_kinematics(OcpWorkspace& ws, int i) const;

  // stage cost (4) at stage i (1-based) from the predicted state in ws; fills
  // the stage gradients when with_gradient, and ws.hess_stage when with_hessian
  double stage_cost(const OcpInput& in, int i, OcpWorkspace& ws, bool with_gradient,
                    bool with_hessian) const;

  RobotModel model_;
  Path path_;
  OcpConfig config_;
  Eigen::MatrixXd constraint_matrix_;
  std::uint64_t id_;  // OcpWorkspace::kin_owner: one per constructed OCP, kept by copies
};

}  // namespace ppfc
