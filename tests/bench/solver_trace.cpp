// ppfc-bench --trace: see solver_trace.hpp.

#include "solver_trace.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "gap_check.hpp"
#include "ppfc/qp_solver.hpp"

namespace ppfc::bench {

namespace {

std::string segments_text(const Eigen::VectorXi& k_hat, int k0) {
  std::string s;
  for (Eigen::Index i = 0; i < k_hat.size(); ++i) {
    s += (i ? " " : "") + std::to_string(k_hat(i) - k0);
  }
  return s;
}

// the step the SQP's QP proposes at mu: the Gauss-Newton model, the exact
// limits (14b,c) shifted to mu
struct ModelStep {
  Eigen::VectorXd d;
  double predicted = 0.0;  // -(g^T d + d^T H d / 2)
  double slope = 0.0;      // g^T d
  int active = 0;
  QpStatus status = QpStatus::optimal;
};

ModelStep model_step(const Ocp& ocp, const OcpInput& in, const Eigen::VectorXd& mu) {
  const int nv = ocp.num_variables(), nc = ocp.num_constraints();
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  Eigen::VectorXd g(nv), lower(nc), upper(nc);
  Eigen::MatrixXd H(nv, nv);
  ocp.cost_gradient(in, mu, ws, g, &H);
  ocp.constraint_bounds(in, lower, upper);
  const Eigen::VectorXd values = ocp.constraint_matrix() * mu;
  QpSolver qp(nv, nc);
  ModelStep s;
  s.status = qp.solve(H, g, ocp.constraint_matrix(), lower - values, upper - values, 400);
  s.d = qp.x();
  s.slope = g.dot(s.d);
  s.predicted = -(s.slope + 0.5 * s.d.dot(H * s.d));
  s.active = qp.active_count();
  return s;
}

}  // namespace

SolveStatus kink_sqp(const Ocp& ocp, const OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu,
                     const SolverOptions& options, int& iterations, bool end_as_bound) {
  const int nv = ocp.num_variables(), nc = ocp.num_constraints();
  const Eigen::MatrixXd& A = ocp.constraint_matrix();
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  Eigen::VectorXd lower(nc), upper(nc), g(nv), best_g(nv), d(nv);
  Eigen::MatrixXd H(nv, nv);
  ocp.constraint_bounds(in, lower, upper);
  double f = ocp.cost(in, mu, ws);
  iterations = 0;
  for (int it = 0; it < options.max_sqp_iterations; ++it) {
    ++iterations;
    std::vector<Kink> kinks = kinks_at(ocp, in, mu, 1e-7);
    kinks.resize(std::min<size_t>(kinks.size(), 3));
    const int K = static_cast<int>(kinks.size());
    // the limits, and each kink as a row: lambda_k + w_k^T d on the piece's side
    Eigen::MatrixXd A_ext(nc + K, nv);
    Eigen::VectorXd lo(nc + K), up(nc + K);
    A_ext.topRows(nc) = A;
    lo.head(nc) = lower - A * mu;
    up.head(nc) = upper - A * mu;
    QpSolver qp(nv, nc + K);
    double best = -std::numeric_limits<double>::infinity();
    for (int pattern = 0; pattern < (1 << K); ++pattern) {
      bool skip = false;
      for (int k = 0; k < K; ++k) skip |= end_as_bound && kinks[k].at_end && (pattern & (1 << k));
      if (skip) continue;  // past dp_k is the next segment's, Algorithm 1's business
      for (int k = 0; k < K; ++k) {
        const double into = kinks[k].into(pattern & (1 << k));
        A_ext.row(nc + k) = kinks[k].w.transpose();
        const double to_clamp = kinks[k].clamp - kinks[k].lambda;
        lo(nc + k) = into > 0 ? to_clamp : -std::numeric_limits<double>::infinity();
        up(nc + k) = into > 0 ? std::numeric_limits<double>::infinity() : to_clamp;
      }
      // the piece's gradient and Gauss-Newton model, 1e-9 m into it
      ocp.cost_gradient(in, into_piece(mu, kinks, pattern, 1e-9), ws, g, &H);
      if (qp.solve(H, g, A_ext, lo, up, options.max_qp_iterations) != QpStatus::optimal) continue;
      const double predicted = -(g.dot(qp.x()) + 0.5 * qp.x().dot(H * qp.x()));
      if (predicted > best) {
        best = predicted;
        d = qp.x();
        best_g = g;
      }
    }
    if (!std::isfinite(best)) return SolveStatus::failed;
    if (d.lpNorm<Eigen::Infinity>() < options.step_tolerance ||
        best < options.decrease_tolerance * (1.0 + std::abs(f))) {
      return SolveStatus::converged;
    }
    double alpha = 1.0, f_trial = f;
    const double slope = best_g.dot(d);
    int trials = 0;
    for (; trials < options.max_line_search_steps; ++trials, alpha *= 0.5) {
      f_trial = ocp.cost(in, mu + alpha * d, ws);
      if (f_trial <= f + options.armijo * alpha * slope) break;
    }
    if (trials == options.max_line_search_steps) return SolveStatus::stalled;
    mu += alpha * d;
    f = f_trial;
  }
  return SolveStatus::iteration_limit;
}

SolveStatus kink_solve(const Ocp& ocp, OcpInput& in, Eigen::Ref<Eigen::VectorXd> mu,
                       const SolverOptions& options, bool end_as_bound, int& outer, int& sqp) {
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  Eigen::VectorXd start = mu;
  Eigen::VectorXi k_prev = in.k_hat;
  SolveStatus status = SolveStatus::iteration_limit;
  outer = sqp = 0;
  for (int it = 0; it < options.max_outer_iterations; ++it) {
    ocp.update_segments(in, mu, ws);
    if (it > 0 && in.k_hat == k_prev) break;
    k_prev = in.k_hat;
    ++outer;
    start = mu;
    int iterations = 0;
    status = kink_sqp(ocp, in, mu, options, iterations, end_as_bound);
    sqp += iterations;
    if (!usable(status) || (mu - start).lpNorm<Eigen::Infinity>() < options.outer_tolerance) break;
  }
  in.k_hat = k_prev;
  return status;
}

void trace_solve(std::FILE* out, const Ocp& ocp, const OcpInput& in0,
                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                 const Eigen::Ref<const Eigen::VectorXi>& k_hat, const SolverOptions& options,
                 size_t index) {
  SolverOptions o = options;
  o.time_limit_s = std::numeric_limits<double>::infinity();  // the same steps on any machine
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  const int k0 = in0.k0;

  // SqpSolver::solve as the benchmark runs it
  SqpSolver real(ocp, o);
  Eigen::VectorXd mu = mu0;
  const SolveStats st = real.solve(in0, mu);
  const OcpInput& in = real.problem();
  OcpInput recorded = in0;
  recorded.k_hat = k_hat;
  std::fprintf(out,
               "trace of instance %zu (k0 = %d; segments below relative to k0): solve() %s after "
               "%d outer, %d SQP iterations, cost %.10f; recorded K_hat [%s], ours [%s]\n",
               index, k0, to_string(st.status), st.outer_iterations, st.sqp_iterations,
               ocp.cost(recorded, mu, ws), segments_text(k_hat, k0).c_str(),
               segments_text(in.k_hat, k0).c_str());

  // Algorithm 2 step by step
  SqpSolver inner(ocp, o);
  OcpInput e = in0;
  Eigen::VectorXd m = mu0, m_prev = mu0, last_start = mu0;
  Eigen::VectorXi k_prev = e.k_hat;
  for (int outer = 0; outer < o.max_outer_iterations; ++outer) {
    ocp.update_segments(e, m, ws);
    if (outer > 0 && e.k_hat == k_prev) {
      std::fprintf(out, "  outer %d: K_hat [%s] unchanged: converged\n", outer + 1,
                   segments_text(e.k_hat, k0).c_str());
      break;
    }
    k_prev = e.k_hat;
    m_prev = m;
    last_start = m;
    const double before = ocp.cost(e, m, ws);
    const SolveStatus status = inner.solve_fixed_segments(e, m);
    const double step = (m - m_prev).lpNorm<Eigen::Infinity>();
    std::fprintf(out,
                 "  outer %d: K_hat [%s], SQP %s after %d iterations, cost %.10f -> %.10f, "
                 "||mu - mu_p||_inf %.3g\n",
                 outer + 1, segments_text(e.k_hat, k0).c_str(), to_string(status),
                 inner.stats().sqp_iterations, before, ocp.cost(e, m, ws), step);
    if (!usable(status) || step < o.outer_tolerance) break;
    if (outer + 1 == o.max_outer_iterations) {
      std::fprintf(out, "  cap of %d outer iterations\n", o.max_outer_iterations);
    }
  }
  e.k_hat = k_prev;
  std::fprintf(out, "  (step-by-step mu against solve()'s: max |diff| %.2g)\n",
               (m - mu).lpNorm<Eigen::Infinity>());

  // the last inner problem, one SQP iteration at a time
  std::fprintf(out,
               "  last inner problem, K_hat [%s], from the previous outer iterate:\n"
               "    %3s %-15s %18s %10s %10s %10s %10s %9s %8s %10s %3s\n",
               segments_text(e.k_hat, k0).c_str(), "it", "status", "cost", "decrease", "predicted",
               "||d||_inf", "alpha", "stat", "kink m", "QP active", "");
  Eigen::VectorXd x_prev = last_start;
  double f_prev = ocp.cost(e, x_prev, ws);
  for (int it = 1; it <= o.max_sqp_iterations; ++it) {
    SolverOptions oi = o;
    oi.max_sqp_iterations = it;
    SqpSolver s(ocp, oi);
    Eigen::VectorXd x = last_start;
    const SolveStatus status = s.solve_fixed_segments(e, x);
    const ModelStep step = model_step(ocp, e, x_prev);
    const double dd = step.d.squaredNorm();
    const double alpha = dd > 0.0 ? (x - x_prev).dot(step.d) / dd : 0.0;
    const double f = ocp.cost(e, x, ws);
    const KktCheck c = check_kkt(ocp, e, x);
    std::fprintf(out, "    %3d %-15s %18.10f %10.3g %10.3g %10.3g %10.3g %9.1e %8.1e %10d\n", it,
                 to_string(status), f, f_prev - f, step.predicted, step.d.lpNorm<Eigen::Infinity>(),
                 alpha, c.stationarity, c.kink_distance, step.active);
    if (s.stats().sqp_iterations < it || status != SolveStatus::iteration_limit) break;
    x_prev = x;
    f_prev = f;
  }

  // the recorded K_hat from the warm start (what IPOPT and SLSQP solve), by
  // our SQP with the options above and with tight ones
  for (int tight = 0; tight < 2; ++tight) {
    SolverOptions ot = o;
    if (tight) {
      ot.max_sqp_iterations = 200;
      ot.step_tolerance = 1e-12;
      ot.decrease_tolerance = 1e-16;
      ot.stall_tolerance = 0.0;
    }
    SqpSolver s(ocp, ot);
    Eigen::VectorXd x = mu0;
    const SolveStatus status = s.solve_fixed_segments(recorded, x);
    const KktCheck c = check_kkt(ocp, recorded, x);
    std::fprintf(out,
                 "  recorded K_hat from the warm start, %s options: %s after %d SQP iterations, "
                 "cost %.10f, stationarity %.1e, kink distance %.1e m\n",
                 tight ? "tight" : "these", to_string(status), s.stats().sqp_iterations,
                 ocp.cost(recorded, x, ws), c.stationarity, c.kink_distance);
  }

  // the proposed change, kink rows in the QP (kink_sqp): the last inner
  // problem from the same start, then Algorithm 2 around it; both sides of
  // every kink, or a segment's end as a bound
  for (int variant = 0; variant < 2; ++variant) {
    const bool end_as_bound = variant == 1;
    const char* name = end_as_bound ? "kink rows, dp_k a bound" : "kink rows, both sides";
    {
      Eigen::VectorXd x = last_start;
      int iterations = 0;
      const SolveStatus status = kink_sqp(ocp, e, x, o, iterations, end_as_bound);
      std::fprintf(out, "  %s: the last inner problem %s after %d SQP iterations, cost %.10f\n",
                   name, to_string(status), iterations, ocp.cost(e, x, ws));
    }
    OcpInput p = in0;
    Eigen::VectorXd x = mu0;
    int outer = 0, total = 0;
    const SolveStatus status = kink_solve(ocp, p, x, o, end_as_bound, outer, total);
    std::fprintf(out,
                 "  %s: Algorithm 2 from the warm start, %d outer, %d SQP iterations, last %s, "
                 "K_hat [%s], cost %.10f (with the recorded K_hat %.10f)\n",
                 name, outer, total, to_string(status), segments_text(p.k_hat, k0).c_str(),
                 ocp.cost(p, x, ws), ocp.cost(recorded, x, ws));
  }
}

}  // namespace ppfc::bench
