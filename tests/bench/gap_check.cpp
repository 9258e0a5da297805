// ppfc-bench's check of a cost gap: see gap_check.hpp.

#include "gap_check.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "ppfc/sqp_solver.hpp"
#include "reference_solvers.hpp"

namespace ppfc::bench {

namespace {

// the tool frame, and each joint's origin and axis in the base frame, for q
struct Pose {
  Eigen::Vector3d p, n;
  Eigen::Matrix3Xd origins, axes;
};

Pose chain_pose(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int dof = model.dof();
  Pose pose{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Matrix3Xd(3, dof),
            Eigen::Matrix3Xd(3, dof)};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int j = 0; j < dof; ++j) {
    T = T * model.joint_offsets()[j];
    pose.origins.col(j) = T.translation();
    pose.axes.col(j) = T.linear() * model.joint_axes()[j];
    T = T * Eigen::AngleAxisd(q(j), model.joint_axes()[j]);
  }
  T = T * model.tool_offset();
  pose.p = T.translation();
  pose.n = T.linear().col(2);
  return pose;
}

// segment k of the path: its start, unit direction, length, the rotation
// from n_k to n_{k+1}, and the plane normal (9) from the halfway normal
struct Segment {
  Eigen::Vector3d start, e, nk, m;
  double length = 0.0;
  Eigen::Quaterniond turn;
  bool curving = false;
};

Segment segment_of(const Path& path, int k) {
  Segment s;
  s.start = path.point(k);
  const Eigen::Vector3d delta = path.point(k + 1) - s.start;
  s.length = delta.norm();
  s.e = delta / s.length;
  s.nk = path.normal(k);
  s.turn = Eigen::Quaterniond::FromTwoVectors(s.nk, path.normal(k + 1));
  s.curving = s.nk.cross(path.normal(k + 1)).norm() > 0.0;
  const Eigen::Vector3d mid = Eigen::Quaterniond::Identity().slerp(0.5, s.turn) * s.nk;
  s.m = (mid - s.e * s.e.dot(mid)).normalized();
  return s;
}

// (2) summed out: q_i = q0 + i dt qd0 + dt^2 sum_{j <= i} (i - j + 1/2) u_j
void predict_state(const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu, int n,
                   double dt, int i, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  q = in.q0 + (i * dt) * in.qd0;
  qd = in.qd0;
  for (int j = 1; j <= i; ++j) {
    const auto u = mu.segment((j - 1) * n, n);
    q += (dt * dt * (i - j + 0.5)) * u;
    qd += dt * u;
  }
}

// the rows of (14b,c): lower <= A mu <= upper
struct Rows {
  Eigen::VectorXd lower, upper, values;
};

Rows rows_at(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu) {
  Rows r{Eigen::VectorXd(ocp.num_constraints()), Eigen::VectorXd(ocp.num_constraints()),
         ocp.constraint_matrix() * mu};
  ocp.constraint_bounds(in, r.lower, r.upper);
  return r;
}

}  // namespace

double independent_cost(const Ocp& ocp, const OcpInput& in,
                        const Eigen::Ref<const Eigen::VectorXd>& mu) {
  const CostGains& g = ocp.config().gains;
  const int n = ocp.dof(), hp = ocp.horizon();
  const double dt = ocp.config().dt;
  double total = 0.0;
  Eigen::VectorXd q, qd;
  for (int i = 1; i <= hp; ++i) {
    predict_state(in, mu, n, dt, i, q, qd);
    const Pose pose = chain_pose(ocp.model(), q);
    Eigen::Vector3d pdot = Eigen::Vector3d::Zero();
    for (int j = 0; j < n; ++j) {
      pdot += qd(j) * pose.axes.col(j).cross(pose.p - pose.origins.col(j));
    }
    const Segment s = segment_of(ocp.path(), in.k_hat(i - 1));
    const Eigen::Vector3d v = pose.p - s.start;
    const double lambda = s.e.dot(v);
    // (10)-(11): the offset from the segment's plane, across the segment
    const Eigen::Vector3d offset = v - s.e * s.e.dot(v) - s.m * s.m.dot(v);
    // (7), or PPFC+'s normal at the reference progress
    Eigen::Vector3d n_dt;
    if (ocp.config().alignment == AlignmentNormal::reference) {
      n_dt = in.n_ref.col(i - 1);
    } else {
      const double t = std::clamp(lambda, 0.0, s.length) / s.length;
      n_dt = Eigen::Quaterniond::Identity().slerp(t, s.turn) * s.nk;
    }
    const double align = pose.n.dot(n_dt);
    const double speed = s.e.dot(pdot) - g.pd_dot;
    const double w = i == hp ? ocp.config().terminal_weight : 1.0;
    total += w * (g.k_d * offset.squaredNorm() - g.k_a * align * align + g.k_v * speed * speed +
                  g.k_qd * qd.squaredNorm());
    const auto u = mu.segment((i - 1) * n, n);
    const Eigen::VectorXd u_prev = i == 1 ? in.u0 : Eigen::VectorXd(mu.segment((i - 2) * n, n));
    total += g.k_u * u.squaredNorm() + g.k_du * (u - u_prev).squaredNorm();
  }
  return total;
}

Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& B, const Eigen::VectorXd& b,
                                          int max_iterations) {
  const Eigen::Index m = B.cols();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
  if (m == 0) return z;
  std::vector<bool> passive(static_cast<size_t>(m), false);
  const double tol =
      1e-12 * std::max(1.0, B.lpNorm<Eigen::Infinity>() * b.lpNorm<Eigen::Infinity>());

  // least squares on the passive columns, zero elsewhere
  auto solve_passive = [&]() {
    std::vector<Eigen::Index> cols;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (passive[static_cast<size_t>(j)]) cols.push_back(j);
    }
    Eigen::MatrixXd P(B.rows(), static_cast<Eigen::Index>(cols.size()));
    for (size_t c = 0; c < cols.size(); ++c) P.col(static_cast<Eigen::Index>(c)) = B.col(cols[c]);
    const Eigen::VectorXd y = P.colPivHouseholderQr().solve(b);
    Eigen::VectorXd s = Eigen::VectorXd::Zero(m);
    for (size_t c = 0; c < cols.size(); ++c) s(cols[c]) = y(static_cast<Eigen::Index>(c));
    return s;
  };

  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd w = B.transpose() * (b - B * z);
    Eigen::Index best = -1;
    double best_w = tol;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (!passive[static_cast<size_t>(j)] && w(j) > best_w) {
        best_w = w(j);
        best = j;
      }
    }
    if (best < 0) break;
    passive[static_cast<size_t>(best)] = true;
    for (int inner = 0; inner < max_iterations; ++inner) {
      const Eigen::VectorXd s = solve_passive();
      double alpha = 1.0;
      bool feasible = true;
      for (Eigen::Index j = 0; j < m; ++j) {
        if (passive[static_cast<size_t>(j)] && s(j) <= 0.0) {
          feasible = false;
          alpha = std::min(alpha, z(j) / (z(j) - s(j)));
        }
      }
      if (feasible) {
        z = s;
        break;
      }
      z += alpha * (s - z);
      for (Eigen::Index j = 0; j < m; ++j) {
        if (passive[static_cast<size_t>(j)] &&
            z(j) <= 1e-15 * std::max(1.0, z.lpNorm<Eigen::Infinity>())) {
          passive[static_cast<size_t>(j)] = false;
          z(j) = 0.0;
        }
      }
    }
  }
  return z;
}

namespace {

// fills c.lambda and c.kink_distance; returns the stages on a kink
std::vector<Kink> stages_on_kinks(const Ocp& ocp, const OcpInput& in,
                                  const Eigen::Ref<const Eigen::VectorXd>& mu, double tol,
                                  KktCheck& c) {
  const int n = ocp.dof(), hp = ocp.horizon();
  const double dt = ocp.config().dt;
  std::vector<Kink> kinks;
  c.lambda.resize(hp);
  c.kink_distance = std::numeric_limits<double>::infinity();
  Eigen::VectorXd q, qd;
  for (int i = 1; i <= hp; ++i) {
    predict_state(in, mu, n, dt, i, q, qd);
    const Pose pose = chain_pose(ocp.model(), q);
    const Segment s = segment_of(ocp.path(), in.k_hat(i - 1));
    const double lambda = s.e.dot(pose.p - s.start);
    c.lambda(i - 1) = lambda;
    if (!s.curving || ocp.config().alignment == AlignmentNormal::reference) continue;
    const bool at_end = std::abs(lambda - s.length) < std::abs(lambda);
    const double d = at_end ? std::abs(lambda - s.length) : std::abs(lambda);
    c.kink_distance = std::min(c.kink_distance, d);
    if (d > tol) continue;
    // lambda = e^T (p(q_i) - p_k): d lambda / d u_j = dt^2 (i - j + 1/2) J_p^T e, j <= i
    Eigen::VectorXd jpe(n);
    for (int j = 0; j < n; ++j) {
      jpe(j) = s.e.dot(pose.axes.col(j).cross(pose.p - pose.origins.col(j)));
    }
    Kink k{i, at_end, at_end ? s.length : 0.0, lambda, Eigen::VectorXd::Zero(n * hp)};
    for (int j = 1; j <= i; ++j) k.w.segment((j - 1) * n, n) = (dt * dt * (i - j + 0.5)) * jpe;
    kinks.push_back(std::move(k));
  }
  return kinks;
}

}  // namespace

std::vector<Kink> kinks_at(const Ocp& ocp, const OcpInput& in,
                           const Eigen::Ref<const Eigen::VectorXd>& mu, double tol) {
  KktCheck unused;
  return stages_on_kinks(ocp, in, mu, tol, unused);
}

Eigen::VectorXd into_piece(const Eigen::Ref<const Eigen::VectorXd>& mu,
                           const std::vector<Kink>& kinks, int pattern, double depth) {
  const int K = static_cast<int>(kinks.size());
  if (K == 0) return mu;
  Eigen::MatrixXd W(mu.size(), K);
  Eigen::VectorXd shift(K);
  for (int k = 0; k < K; ++k) {
    const bool beyond = pattern & (1 << k);
    W.col(k) = kinks[k].w;
    shift(k) = kinks[k].clamp + kinks[k].into(beyond) * depth - kinks[k].lambda;
  }
  return mu + W * (W.transpose() * W).ldlt().solve(shift);
}

KktCheck check_kkt(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu,
                   const KktOptions& options) {
  const int nv = ocp.num_variables(), hp = ocp.horizon();
  const Eigen::MatrixXd& A = ocp.constraint_matrix();
  KktCheck c;
  OcpWorkspace ws(ocp.dof(), hp);
  Eigen::VectorXd gradient(nv);
  c.cost = ocp.cost_gradient(in, mu, ws, gradient);
  c.independent_cost = independent_cost(ocp, in, mu);
  c.gradient_norm = gradient.lpNorm<Eigen::Infinity>();

  // the analytic gradient against central differences of the independent cost
  Eigen::VectorXd x = mu, fd(nv);
  for (int j = 0; j < nv; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(mu(j)));
    x(j) = mu(j) + h;
    const double f_plus = independent_cost(ocp, in, x);
    x(j) = mu(j) - h;
    const double f_minus = independent_cost(ocp, in, x);
    x(j) = mu(j);
    fd(j) = (f_plus - f_minus) / (2 * h);
  }
  c.gradient_error = (gradient - fd).lpNorm<Eigen::Infinity>() / std::max(1.0, c.gradient_norm);

  // active rows; multipliers by NNLS: grad = sum_r s_r y_r a_r, y_r >= 0,
  // s_r = +1 at a lower bound, -1 at an upper one
  const Rows rows = rows_at(ocp, in, mu);
  c.violation = reference::constraint_violation(ocp, in, mu);
  std::vector<double> slacks;
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    const double lo = rows.values(r) - rows.lower(r), up = rows.upper(r) - rows.values(r);
    if (lo <= options.active_tol) {
      c.active_rows.push_back(static_cast<int>(r) + 1);
      slacks.push_back(lo);
    } else if (up <= options.active_tol) {
      c.active_rows.push_back(-static_cast<int>(r) - 1);
      slacks.push_back(up);
    }
  }
  c.active = static_cast<int>(c.active_rows.size());
  Eigen::MatrixXd B(nv, c.active);
  for (int a = 0; a < c.active; ++a) {
    const int r = std::abs(c.active_rows[a]) - 1;
    B.col(a) = (c.active_rows[a] > 0 ? 1.0 : -1.0) * A.row(r).transpose();
  }

  // where each stage sits on its segment, and the stages on a kink of (7)
  std::vector<Kink> kinks = stages_on_kinks(ocp, in, mu, options.kink_tol, c);
  c.kink_stages = static_cast<int>(kinks.size());
  kinks.resize(std::min<size_t>(kinks.size(), 4));

  // J is smooth on each side of a kink: on a kink, mu must be a KKT point of
  // every piece that meets there, each with its kinks as bounds (the piece
  // inside the segment with lambda <= dp_k, or >= 0, the piece beyond with
  // the other sign). One piece per side pattern; each piece's gradient is
  // the analytic one 1e-9 m into it.
  const int K = std::min(c.kink_stages, 4);
  c.pieces = 1 << K;
  c.newton_decrease = 0.0;
  c.newton_step = Eigen::VectorXd::Zero(nv);
  c.min_reduced_eigenvalue = std::numeric_limits<double>::infinity();
  c.max_reduced_eigenvalue = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd g_plus(nv), g_minus(nv), g_piece(nv);
  for (int pattern = 0; pattern < c.pieces; ++pattern) {
    Eigen::MatrixXd C(nv, c.active + K);
    C.leftCols(c.active) = B;
    for (int k = 0; k < K; ++k) {
      // the piece's bound, as a lower one
      C.col(c.active + k) = kinks[k].into(pattern & (1 << k)) * kinks[k].w;
    }
    const Eigen::VectorXd mu_piece = into_piece(mu, kinks, pattern, 1e-9);
    ocp.cost_gradient(in, mu_piece, ws, g_piece);
    const Eigen::VectorXd y = nonnegative_least_squares(C, g_piece);
    const Eigen::VectorXd residual = g_piece - C * y;
    c.stationarity_abs = std::max(c.stationarity_abs, residual.lpNorm<Eigen::Infinity>());
    c.stationarity = std::max(c.stationarity, residual.lpNorm<Eigen::Infinity>() /
                                                  std::max(1.0, g_piece.lpNorm<Eigen::Infinity>()));
    c.multiplier_norm = std::max(c.multiplier_norm, y.size() ? y.lpNorm<Eigen::Infinity>() : 0.0);
    for (int a = 0; a < c.active; ++a) {
      c.complementarity =
          std::max(c.complementarity, std::abs(y(a) * slacks[static_cast<size_t>(a)]));
    }

    // the exact Hessian H of the piece, by central differences of the
    // analytic gradient
    // (1e-9 m into a piece, steps of kink_hessian_step move lambda by
    // about 2e-11 m: they stay in it)
    Eigen::MatrixXd H(nv, nv);
    const double h = (K > 0 ? options.kink_hessian_step : options.hessian_step) *
                     std::max(1.0, mu.lpNorm<Eigen::Infinity>());
    Eigen::VectorXd xp = mu_piece;
    for (int j = 0; j < nv; ++j) {
      xp(j) = mu_piece(j) + h;
      ocp.cost_gradient(in, xp, ws, g_plus);
      xp(j) = mu_piece(j) - h;
      ocp.cost_gradient(in, xp, ws, g_minus);
      xp(j) = mu_piece(j);
      H.col(j) = (g_plus - g_minus) / (2 * h);
    }
    H = 0.5 * (H + H.transpose()).eval();

    // second order on the null space Z of the active rows and the kinks
    Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(nv, nv);
    if (C.cols() > 0) {
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(C);
      const Eigen::MatrixXd Q = qr.householderQ();
      Z = Q.rightCols(nv - qr.rank());
    }
    c.reduced_dimension = static_cast<int>(Z.cols());
    c.sign_residual = std::max(
        c.sign_residual, (residual - Z * (Z.transpose() * residual)).lpNorm<Eigen::Infinity>());
    if (Z.cols() > 0) {
      const Eigen::VectorXd ev =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Z.transpose() * H * Z).eigenvalues();
      c.min_reduced_eigenvalue = std::min(c.min_reduced_eigenvalue, ev(0));
      c.max_reduced_eigenvalue = std::max(c.max_reduced_eigenvalue, ev(ev.size() - 1));
    }

    // what the exact-Hessian step would still gain: min g^T d + d^T H d / 2
    // s.t. C^T d >= 0 (the active rows and the piece's kinks), by its dual
    // min_{y >= 0} ||L^{-1} (g - C y)||^2 / 2 with H = L L^T: an NNLS in
    // H's metric. Wrong-signed multipliers count here too.
    const Eigen::LLT<Eigen::MatrixXd> llt(H);
    if (llt.info() != Eigen::Success) {
      c.newton_decrease = std::numeric_limits<double>::infinity();
      c.newton_step.setZero(nv);
      continue;
    }
    // (an Eigen triangular solve of a matrix with no columns reads its
    // first coefficient: UBSan's null reference)
    Eigen::MatrixXd M(nv, C.cols());
    if (C.cols() > 0) M = llt.matrixL().solve(C);
    const Eigen::VectorXd v = llt.matrixL().solve(g_piece);
    const Eigen::VectorXd y_h = nonnegative_least_squares(M, v);
    const double decrease = 0.5 * (v - M * y_h).squaredNorm();
    if (decrease >= c.newton_decrease) {
      // the primal step d = -H^{-1} (g - C y) of the piece that gains most
      c.newton_decrease = decrease;
      c.newton_step = -llt.matrixU().solve(v - M * y_h);
    }
  }
  if (!(c.min_reduced_eigenvalue <= c.max_reduced_eigenvalue)) {
    c.min_reduced_eigenvalue = c.max_reduced_eigenvalue = 0.0;  // no free direction
  }

  OcpInput again = in;
  ocp.update_segments(again, mu, ws);
  c.segments = again.k_hat;
  c.segments_consistent = again.k_hat == in.k_hat;
  c.consistent_cost = ocp.cost(again, mu, ws);
  return c;
}

ThirdSolverResult solve_with_ccsaq(const Ocp& ocp, const OcpInput& in,
                                   const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                   const reference::SlsqpOptions& options) {
  const reference::ReferenceResult r =
      reference::solve_with_nlopt(ocp, in, mu0, reference::NloptAlgorithm::ccsaq, options);
  ThirdSolverResult result;
  result.status = r.status;
  result.mu = r.mu;
  result.evaluations = r.iterations;
  // CCSAQ ends up to ~1e-5 outside rows it presses against: its point
  // projected onto (14b,c) (least squares), so that its cost compares
  result.violation = reference::constraint_violation(ocp, in, result.mu);
  if (result.violation > 0.0) {
    SqpSolver projection(ocp, SolverOptions{});
    if (projection.project_feasible(in, result.mu) != QpStatus::optimal) {
      result.status += ", projection failed";
    }
  }
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  result.cost = ocp.cost(in, result.mu, ws);
  result.moved = (result.mu - mu0).lpNorm<Eigen::Infinity>();
  if (reference::constraint_violation(ocp, in, result.mu) > 1e-12) {
    result.cost = std::numeric_limits<double>::infinity();
  }
  return result;
}

ThirdSolverResult solve_with_exact_newton(const Ocp& ocp, const OcpInput& in,
                                          const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                          int max_iterations, const KktOptions& options) {
  ThirdSolverResult result;
  result.mu = mu0;
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  double f = ocp.cost(in, result.mu, ws);
  result.status = "iteration_limit";
  for (int it = 0; it < max_iterations; ++it) {
    const KktCheck c = check_kkt(ocp, in, result.mu, options);
    if (!std::isfinite(c.newton_decrease)) {
      result.status = "not convex";
      break;
    }
    if (c.newton_decrease <= 1e-14 * std::max(1.0, std::abs(f))) {
      result.status = "converged";
      break;
    }
    // the longest feasible part of the step, then backtracking (Armijo)
    const Eigen::VectorXd& d = c.newton_step;
    const Rows rows = rows_at(ocp, in, result.mu);
    const Eigen::VectorXd Ad = ocp.constraint_matrix() * d;
    double alpha = 1.0;
    for (Eigen::Index r = 0; r < Ad.size(); ++r) {
      if (Ad(r) > 0.0) alpha = std::min(alpha, (rows.upper(r) - rows.values(r)) / Ad(r));
      if (Ad(r) < 0.0) alpha = std::min(alpha, (rows.lower(r) - rows.values(r)) / Ad(r));
    }
    alpha = std::max(alpha, 0.0);
    double f_trial = f;
    for (int trial = 0; trial < 40; ++trial, alpha *= 0.5) {
      f_trial = ocp.cost(in, result.mu + alpha * d, ws);
      if (f_trial < f - 1e-4 * alpha * c.newton_decrease) break;
    }
    ++result.evaluations;
    if (!(f_trial < f)) {
      result.status = "no decrease";
      break;
    }
    result.mu += alpha * d;
    f = f_trial;
  }
  result.cost = f;
  result.moved = (result.mu - mu0).lpNorm<Eigen::Infinity>();
  result.violation = reference::constraint_violation(ocp, in, result.mu);
  return result;
}

const char* to_string(GapVerdict v) {
  switch (v) {
    case GapVerdict::different_local_minimum:
      return "different local minimum";
    case GapVerdict::ours_not_stationary:
      return "ours not stationary: fixable";
    case GapVerdict::reference_not_minimum:
      return "reference not a local minimum";
  }
  return "unknown";
}

GapCase check_gap(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& ours,
                  const Eigen::Ref<const Eigen::VectorXd>& ref, const std::string& reference_name,
                  double scale, const GapOptions& options) {
  GapCase g;
  g.reference = reference_name;
  g.scale = scale;
  g.ours = check_kkt(ocp, in, ours, options.kkt);
  g.ref = check_kkt(ocp, in, ref, options.kkt);
  g.ours_cost = g.ours.cost;
  g.ref_cost = g.ref.cost;
  g.gap = (g.ours_cost - g.ref_cost) / scale;
  g.third_from_ours = solve_with_ccsaq(ocp, in, ours, options.third);
  g.third_from_ref = solve_with_ccsaq(ocp, in, ref, options.third);
  g.newton_from_ours =
      solve_with_exact_newton(ocp, in, ours, options.newton_iterations, options.kkt);
  g.newton_from_ref = solve_with_exact_newton(ocp, in, ref, options.newton_iterations, options.kkt);

  g.max_du = (ours - ref).lpNorm<Eigen::Infinity>();
  std::vector<int> a = g.ours.active_rows, b = g.ref.active_rows, diff;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
  g.active_differ = static_cast<int>(diff.size());
  g.segments_differ = static_cast<int>((g.ours.segments.array() != g.ref.segments.array()).count());
  g.max_dlambda = (g.ours.lambda - g.ref.lambda).lpNorm<Eigen::Infinity>();

  // what could still be gained at each point, against the gap
  const double gap_abs = std::max(g.ours_cost - g.ref_cost, 0.0);
  const double floor = 1e-10 * scale;
  auto passes = [&](const KktCheck& c, const ThirdSolverResult& third,
                    const ThirdSolverResult& newton, double cost, std::string& failed) {
    const double third_gain = cost - third.cost;
    failed.clear();
    if (c.violation > 1e-9) failed += " infeasible";
    if (c.newton_decrease > std::max(options.newton_fraction * gap_abs, floor)) failed += " newton";
    if (third_gain > std::max(options.downhill_fraction * gap_abs, floor)) failed += " ccsaq";
    if (cost - newton.cost > std::max(options.downhill_fraction * gap_abs, floor)) {
      failed += " newton-descends";
    }
    if (!c.second_order()) failed += " hessian";
    return failed.empty();
  };
  std::string ours_failed, ref_failed;
  g.ours_local_minimum =
      passes(g.ours, g.third_from_ours, g.newton_from_ours, g.ours_cost, ours_failed);
  g.ref_local_minimum = passes(g.ref, g.third_from_ref, g.newton_from_ref, g.ref_cost, ref_failed);

  char why[800];
  auto point = [](const KktCheck& c, const ThirdSolverResult& third,
                  const ThirdSolverResult& newton, double cost) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "stationarity %.1e (abs %.1e), Newton step gains %.1e, reduced Hessian eig "
                  "[%.2g, %.2g], %d stages on a kink (nearest %.1e m), CCSAQ gains %.1e, exact "
                  "Newton gains %.1e in %d steps",
                  c.stationarity, c.stationarity_abs, c.newton_decrease, c.min_reduced_eigenvalue,
                  c.max_reduced_eigenvalue, c.kink_stages, c.kink_distance, cost - third.cost,
                  cost - newton.cost, newton.evaluations);
    return std::string(text);
  };
  if (g.ours_local_minimum && g.ref_local_minimum && g.max_du > 1e-6) {
    g.verdict = GapVerdict::different_local_minimum;
  } else if (!g.ours_local_minimum) {
    g.verdict = GapVerdict::ours_not_stationary;
  } else {
    g.verdict = GapVerdict::reference_not_minimum;
  }
  std::snprintf(why, sizeof why, "gap %.3g; ours:%s %s; ref:%s %s", gap_abs,
                ours_failed.empty() ? "" : (" fails" + ours_failed + ",").c_str(),
                point(g.ours, g.third_from_ours, g.newton_from_ours, g.ours_cost).c_str(),
                ref_failed.empty() ? "" : (" fails" + ref_failed + ",").c_str(),
                point(g.ref, g.third_from_ref, g.newton_from_ref, g.ref_cost).c_str());
  g.why = why;
  return g;
}

}  // namespace ppfc::bench
