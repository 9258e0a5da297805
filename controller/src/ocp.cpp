#include "ppfc/ocp.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "ppfc/error.hpp"

namespace ppfc {

namespace {

// coefficient of u_j in q_i, from (2): dt^2 (1/2 + (i - j)), j <= i (20)
double position_coefficient(double dt, int i, int j) { return dt * dt * (0.5 + (i - j)); }

// u_{i-1} for stage i (1-based): the previous input u0 for i = 1
Eigen::Ref<const Eigen::VectorXd> previous_input(const OcpInput& in,
                                                 const Eigen::Ref<const Eigen::VectorXd>& mu, int i,
                                                 int n) {
  if (i == 1) return in.u0;
  return mu.segment((i - 2) * n, n);
}

std::uint64_t next_ocp_id() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

OcpInput::OcpInput(int dof, int horizon)
    : q0(Eigen::VectorXd::Zero(dof)),
      qd0(Eigen::VectorXd::Zero(dof)),
      u0(Eigen::VectorXd::Zero(dof)),
      k_hat(Eigen::VectorXi::Zero(horizon)),
      n_ref(Eigen::Matrix3Xd::Zero(3, horizon)) {}

OcpWorkspace::OcpWorkspace(int dof, int horizon)
    : q(dof, horizon),
      qd(dof, horizon),
      kin(horizon, Kinematics(dof)),
      kin_q(dof, horizon),
      djp(3, dof),
      grad_q(dof, horizon),
      grad_qd(dof, horizon),
      hess_stage(2 * dof, 2 * dof),
      state_stage(2 * dof, 2 * dof),
      jac_align(3, dof),
      row_v(2 * dof),
      jp_e(dof),
      jp_m(dof),
      mu_perturbed(dof * horizon) {}

Ocp::Ocp(RobotModel model, Path path, OcpConfig config)
    : model_(std::move(model)), path_(std::move(path)), config_(config), id_(next_ocp_id()) {
  const CostGains& g = config_.gains;
  if (config_.horizon < 1) throw Error("ocp: horizon must be at least 1");
  if (!(config_.dt > 0.0)) throw Error("ocp: dt must be positive");
  const double gains[] = {g.k_u, g.k_du, g.k_qd, g.k_d, g.k_a, g.k_v};
  const char* names[] = {"k_u", "k_du", "k_qd", "k_d", "k_a", "k_v"};
  for (int i = 0; i < 6; ++i) {
    if (!(gains[i] >= 0.0) || !std::isfinite(gains[i])) {
      throw Error(std::string("ocp: gain ") + names[i] + " must be finite and >= 0, found " +
                  std::to_string(gains[i]));
    }
  }
  if (!(g.k_u > 0.0)) throw Error("ocp: k_u must be positive (it makes the QP strictly convex)");
  if (!(config_.terminal_weight >= 0.0) || !std::isfinite(config_.terminal_weight)) {
    throw Error("ocp: terminal_weight must be finite and >= 0, found " +
                std::to_string(config_.terminal_weight));
  }

  // (14b,c): q_i and qd_i are affine in mu; A holds the linear part
  const int n = dof(), hp = horizon();
  constraint_matrix_.setZero(num_constraints(), num_variables());
  for (int i = 1; i <= hp; ++i) {
    for (int j = 1; j <= i; ++j) {
      for (int r = 0; r < n; ++r) {
        constraint_matrix_((i - 1) * n + r, (j - 1) * n + r) =
            position_coefficient(config_.dt, i, j);
        constraint_matrix_(n * hp + (i - 1) * n + r, (j - 1) * n + r) = config_.dt;
      }
    }
  }
}

// (1)-(2)
void Ocp::predict(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                  OcpWorkspace& ws) const {
  const int n = dof();
  const double dt = config_.dt;
  ws.q.col(0) = in.q0 + in.qd0 * dt + mu.head(n) * (0.5 * dt * dt);
  ws.qd.col(0) = in.qd0 + mu.head(n) * dt;
  for (int i = 1; i < horizon(); ++i) {
    const auto u = mu.segment(i * n, n);
    ws.q.col(i) = ws.q.col(i - 1) + ws.qd.col(i - 1) * dt + u * (0.5 * dt * dt);
    ws.qd.col(i) = ws.qd.col(i - 1) + u * dt;
  }
}

void Ocp::constraint_bounds(const OcpInput& in, Eigen::Ref<Eigen::VectorXd> lower,
                            Eigen::Ref<Eigen::VectorXd> upper) const {
  const int n = dof(), hp = horizon();
  for (int i = 1; i <= hp; ++i) {
    // free response of q_i: q0 + i dt qd0
    const auto rows = Eigen::seqN((i - 1) * n, n);
    lower(rows) = model_.q_min() - in.q0 - (i * config_.dt) * in.qd0;
    upper(rows) = model_.q_max() - in.q0 - (i * config_.dt) * in.qd0;
    const auto vrows = Eigen::seqN(n * hp + (i - 1) * n, n);
    lower(vrows) = -model_.qd_max() - in.qd0;
    upper(vrows) = model_.qd_max() - in.qd0;
  }
}

void Ocp::set_reference_normals(OcpInput& in, const SegmentLocation& measured) const {
  const double s0 =
      path_.arc_length(measured.k) + std::clamp(measured.lambda, 0.0, path_.length(measured.k));
  int k = measured.k;
  for (int i = 1; i <= horizon(); ++i) {
    const double s = s0 + i * config_.dt * config_.gains.pd_dot;
    while (k < path_.last_segment() && path_.arc_length(k + 1) <= s) ++k;
    in.n_ref.col(i - 1) = path_.interpolated_normal(k, s - path_.arc_length(k));
  }
}

void Ocp::stage_kinematics(OcpWorkspace& ws, int i) const {
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(dof());
  if (ws.kin_owner == id_ && std::memcmp(ws.kin_q.col(i).data(), ws.q.col(i).data(), bytes) == 0) {
    return;
  }
  if (ws.kin_owner != id_) {
    ws.kin_q.setConstant(std::numeric_limits<double>::quiet_NaN());
    ws.kin_owner = id_;
  }
  forward_kinematics(model_, ws.q.col(i), ws.kin[i]);
  ws.kin_q.col(i) = ws.q.col(i);
}

void Ocp::update_segments(OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                          OcpWorkspace& ws) const {
  predict(in, mu, ws);
  int k = in.k0;
  for (int i = 0; i < horizon(); ++i) {
    stage_kinematics(ws, i);
    k = path_.closest_segment(ws.kin[i].p, k).k;
    in.k_hat(i) = k;
  }
}

// (4) at stage i (1-based) for the fixed segment k_hat_i
namespace {

// what one stage's cost is made of: its segment k, the plane offset (11),
// the interpolated normal (7) and the alignment with it, the segment's
// direction e and the speed error along it, and the derivative direction
// of n_{d,t} (c_k (r x n_{d,t}), zero where (7) clamps lambda)
struct StageTerms {
  int k = 0;
  Eigen::Vector3d s, n_dt, e, dndt_dir, n_cross_ndt;
  double align = 0.0, speed_error = 0.0;
};

// (12): l_g = k_d d^2 - k_a (n^T n_{d,t})^2
double geometric_cost(const CostGains& g, const StageTerms& t) {
  return g.k_d * t.s.squaredNorm() - g.k_a * t.align * t.align;
}

// (13): l_v = k_v (e^T pdot - pdot_d)^2
double speed_cost(const CostGains& g, const StageTerms& t) {
  return g.k_v * t.speed_error * t.speed_error;
}

// (17)-(19): the stage's gradient in q and qd, with (18)'s w d = (I - E E^T)
// (p - p_{d,k}) (docs/paper-notes.md)
void stage_gradient(const CostGains& g, const StageTerms& t, const Kinematics& kin,
                    const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Matrix3Xd& djp,
                    Eigen::Ref<Eigen::VectorXd> gq, Eigen::Ref<Eigen::VectorXd> gqd) {
  const auto Jp = kin.J.topRows<3>();
  const auto Jr = kin.J.bottomRows<3>();
  gq.noalias() = (2.0 * g.k_d) * (Jp.transpose() * t.s);
  gq.noalias() -= (2.0 * g.k_a * t.align * kin.n.dot(t.dndt_dir)) * (Jp.transpose() * t.e);
  gq.noalias() -= (2.0 * g.k_a * t.align) * (Jr.transpose() * t.n_cross_ndt);
  gq.noalias() += (2.0 * g.k_v * t.speed_error) * (djp.transpose() * t.e);
  gqd.noalias() = (2.0 * g.k_v * t.speed_error) * (Jp.transpose() * t.e);
  gqd += (2.0 * g.k_qd) * qd;
}

// Gauss-Newton: a term k ||r||^2 whose residual has Jacobian G adds 2 k G^T G
void stage_hessian(const CostGains& g, const StageTerms& t, const Kinematics& kin,
                   const Eigen::Vector3d& plane_normal, int n, OcpWorkspace& ws) {
  const auto Jp = kin.J.topRows<3>();
  const auto Jr = kin.J.bottomRows<3>();
  auto Hqq = ws.hess_stage.topLeftCorner(n, n);
  // plane distance: G = (I - e e^T - m m^T) J_p, so G^T G = J_p^T J_p - J_p^T e e^T J_p - ...
  ws.jp_e.noalias() = Jp.transpose() * t.e;
  ws.jp_m.noalias() = Jp.transpose() * plane_normal;
  Hqq.noalias() = (2.0 * g.k_d) * (Jp.transpose() * Jp);
  Hqq.noalias() -= (2.0 * g.k_d) * (ws.jp_e * ws.jp_e.transpose());
  Hqq.noalias() -= (2.0 * g.k_d) * (ws.jp_m * ws.jp_m.transpose());
  // alignment as k_a ||n x n_dt||^2 (docs/paper-notes.md): G = [n]x dn_dt/dq + [n_dt]x [n]x J_r
  ws.jac_align.noalias() = kin.n.cross(t.dndt_dir) * ws.jp_e.transpose();
  ws.jac_align.noalias() += (skew(t.n_dt) * skew(kin.n)) * Jr;
  Hqq.noalias() += (2.0 * g.k_a) * (ws.jac_align.transpose() * ws.jac_align);
  // joint velocities: 2 k_qd I on the qd block
  ws.hess_stage.rightCols(n).setZero();
  ws.hess_stage.bottomLeftCorner(n, n).setZero();
  ws.hess_stage.bottomRightCorner(n, n).diagonal().setConstant(2.0 * g.k_qd);
  // speed: r = e^T J_p qd - pd, G = [e^T djp, e^T J_p]
  ws.row_v.head(n).noalias() = t.e.transpose() * ws.djp;
  ws.row_v.tail(n) = ws.jp_e.transpose();
  ws.hess_stage.noalias() += (2.0 * g.k_v) * (ws.row_v.transpose() * ws.row_v);
}

}  // namespace

double Ocp::stage_cost(const OcpInput& in, int i, OcpWorkspace& ws, bool with_gradient,
                       bool with_hessian) const {
  const CostGains& g = config_.gains;
  const Kinematics& kin = ws.kin[i - 1];
  const auto qd = ws.qd.col(i - 1);
  StageTerms t;
  t.k = in.k_hat(i - 1);
  // (11) and (7)
  t.s = path_.plane_offset(t.k, kin.p);
  const double lambda = path_.segment_coordinate(t.k, kin.p);
  const bool at_reference = config_.alignment == AlignmentNormal::reference;
  t.n_dt =
      at_reference ? Eigen::Vector3d(in.n_ref.col(i - 1)) : path_.interpolated_normal(t.k, lambda);
  t.align = kin.n.dot(t.n_dt);
  t.e = path_.direction(t.k);
  t.speed_error = t.e.dot(kin.J.topRows<3>() * qd) - g.pd_dot;

  // (4) without its input terms, the last stage weighted (PPFC+)
  const double w = i == horizon() ? config_.terminal_weight : 1.0;
  const double cost = w * (geometric_cost(g, t) + speed_cost(g, t) + g.k_qd * qd.squaredNorm());
  if (!with_gradient && !with_hessian) return cost;

  // d n_{d,t}/dq = c_k (r x n_{d,t}) e^T J_p inside the segment, 0 where lambda is clamped
  // (and everywhere at the reference progress, which does not move with q)
  const bool inside = !at_reference && lambda > 0.0 && lambda < path_.length(t.k);
  const double c_k = inside ? path_.rotation_angle(t.k) / path_.length(t.k) : 0.0;
  t.dndt_dir = c_k * path_.rotation_axis(t.k).cross(t.n_dt);
  t.n_cross_ndt = kin.n.cross(t.n_dt);
  position_jacobian_derivative(kin, qd, ws.djp);
  if (with_gradient) {
    stage_gradient(g, t, kin, qd, ws.djp, ws.grad_q.col(i - 1), ws.grad_qd.col(i - 1));
    if (w != 1.0) {
      ws.grad_q.col(i - 1) *= w;
      ws.grad_qd.col(i - 1) *= w;
    }
  }
  if (with_hessian) {
    stage_hessian(g, t, kin, path_.plane_normal(t.k), dof(), ws);
    if (w != 1.0) ws.hess_stage *= w;
  }
  return cost;
}

double Ocp::cost(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                 OcpWorkspace& ws) const {
  const CostGains& g = config_.gains;
  const int n = dof();
  predict(in, mu, ws);
  double total = 0.0;
  for (int i = 1; i <= horizon(); ++i) {
    stage_kinematics(ws, i - 1);
    total += stage_cost(in, i, ws, false, false);
    const auto u = mu.segment((i - 1) * n, n);
    const Eigen::Ref<const Eigen::VectorXd> u_prev = previous_input(in, mu, i, n);
    total += g.k_u * u.squaredNorm() + g.k_du * (u - u_prev).squaredNorm();
  }
  return total;
}

namespace {

// the chain rule on both sides of stage i's Gauss-Newton block H_i:
// hessian block (j, l) += M_j^T H_i M_l for j <= l <= i, N = n or Dynamic
template <int N>
void add_stage_hessian(const Eigen::MatrixXd& stage, int n, int i, double dt,
                       Eigen::MatrixXd& hessian) {
  const auto Hqq = stage.block<N, N>(0, 0, n, n);
  const auto Hqv = stage.block<N, N>(0, n, n, n);
  const auto Hvq = stage.block<N, N>(n, 0, n, n);
  const auto Hvv = stage.block<N, N>(n, n, n, n);
  for (int j = 1; j <= i; ++j) {
    const double aj = position_coefficient(dt, i, j);
    for (int l = j; l <= i; ++l) {
      const double al = position_coefficient(dt, i, l);
      hessian.block<N, N>((j - 1) * n, (l - 1) * n, n, n) +=
          (aj * al) * Hqq + (aj * dt) * Hqv + (dt * al) * Hvq + (dt * dt) * Hvv;
    }
  }
}

// the same block's share of the gradient's derivative by x0: q_i moves by
// dq0 + i dt dqd0 and qd_i by dqd0 (2), so stage i's state gradient moves by
// H_i T_i dx0, T_i = [I, i dt I; 0, I], and block j of the gradient by
// (a_ij [I 0] + dt [0 I]) H_i T_i dx0, j <= i
void add_state_hessian(OcpWorkspace& ws, int n, int i, double dt, Eigen::MatrixXd& out) {
  ws.state_stage.leftCols(n) = ws.hess_stage.leftCols(n);
  ws.state_stage.rightCols(n) = (i * dt) * ws.hess_stage.leftCols(n) + ws.hess_stage.rightCols(n);
  for (int j = 1; j <= i; ++j) {
    out.middleRows((j - 1) * n, n) += position_coefficient(dt, i, j) * ws.state_stage.topRows(n) +
                                      dt * ws.state_stage.bottomRows(n);
  }
}

}  // namespace

double Ocp::cost_gradient(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                          OcpWorkspace& ws, Eigen::Ref<Eigen::VectorXd> gradient,
                          Eigen::MatrixXd* hessian, Eigen::MatrixXd* state_hessian) const {
  const CostGains& g = config_.gains;
  const int n = dof(), hp = horizon();
  const double dt = config_.dt;
  predict(in, mu, ws);
  gradient.setZero();
  if (hessian) hessian->setZero();
  if (!hessian) state_hessian = nullptr;
  if (state_hessian) state_hessian->setZero();

  double total = 0.0;
  for (int i = 1; i <= hp; ++i) {
    stage_kinematics(ws, i - 1);
    total += stage_cost(in, i, ws, true, hessian != nullptr);

    // (20)-(21): v^T dq_i/dmu and v^T dqd_i/dmu
    for (int j = 1; j <= i; ++j) {
      gradient.segment((j - 1) * n, n) +=
          position_coefficient(dt, i, j) * ws.grad_q.col(i - 1) + dt * ws.grad_qd.col(i - 1);
    }
    if (hessian) {
      // the Panda's 7 joints at compile time: the same sums, unrolled
      if (n == 7) {
        add_stage_hessian<7>(ws.hess_stage, n, i, dt, *hessian);
      } else {
        add_stage_hessian<Eigen::Dynamic>(ws.hess_stage, n, i, dt, *hessian);
      }
      if (state_hessian) add_state_hessian(ws, n, i, dt, *state_hessian);
    }

    // l_u (docs/paper-notes.md: factor 2 on k_du, blocks at u_{i-1} and u_i only)
    const auto u = mu.segment((i - 1) * n, n);
    const Eigen::Ref<const Eigen::VectorXd> u_prev = previous_input(in, mu, i, n);
    total += g.k_u * u.squaredNorm() + g.k_du * (u - u_prev).squaredNorm();
    gradient.segment((i - 1) * n, n) += 2.0 * g.k_u * u + 2.0 * g.k_du * (u - u_prev);
    if (i > 1) gradient.segment((i - 2) * n, n) -= 2.0 * g.k_du * (u - u_prev);
    if (hessian) {
      hessian->block((i - 1) * n, (i - 1) * n, n, n).diagonal().array() += 2.0 * (g.k_u + g.k_du);
      if (i > 1) {
        hessian->block((i - 2) * n, (i - 2) * n, n, n).diagonal().array() += 2.0 * g.k_du;
        hessian->block((i - 2) * n, (i - 1) * n, n, n).diagonal().array() -= 2.0 * g.k_du;
      }
    }
  }

  if (hessian) {
    // only blocks with j <= l were accumulated: mirror the upper triangle
    for (Eigen::Index c = 0; c < hessian->cols(); ++c) {
      for (Eigen::Index r = c + 1; r < hessian->rows(); ++r) (*hessian)(r, c) = (*hessian)(c, r);
    }
  }
  return total;
}

double Ocp::cost_gradient_fd(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                             OcpWorkspace& ws, Eigen::Ref<Eigen::VectorXd> gradient) const {
  const double f0 = cost(in, mu, ws);
  ws.mu_perturbed = mu;
  for (int v = 0; v < num_variables(); ++v) {
    const double h = 1e-8 * std::max(1.0, std::abs(mu(v)));
    ws.mu_perturbed(v) = mu(v) + h;
    gradient(v) = (cost(in, ws.mu_perturbed, ws) - f0) / h;
    ws.mu_perturbed(v) = mu(v);
  }
  return f0;
}

}  // namespace ppfc
