// What the reference solvers share: the limits (14b,c) at a point, and the
// optimality conditions checked without any solver.

#include "reference_solvers.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ppfc::reference {

double constraint_violation(const Ocp& ocp, const OcpInput& in,
                            const Eigen::Ref<const Eigen::VectorXd>& mu) {
  Eigen::VectorXd lower(ocp.num_constraints()), upper(ocp.num_constraints());
  ocp.constraint_bounds(in, lower, upper);
  const Eigen::VectorXd values = ocp.constraint_matrix() * mu;
  return std::max({0.0, (lower - values).maxCoeff(), (values - upper).maxCoeff()});
}

int active_constraint_count(const Ocp& ocp, const OcpInput& in,
                            const Eigen::Ref<const Eigen::VectorXd>& mu, double tol) {
  Eigen::VectorXd lower(ocp.num_constraints()), upper(ocp.num_constraints());
  ocp.constraint_bounds(in, lower, upper);
  const Eigen::VectorXd values = ocp.constraint_matrix() * mu;
  int count = 0;
  for (Eigen::Index r = 0; r < values.size(); ++r) {
    if (values(r) - lower(r) <= tol || upper(r) - values(r) <= tol) ++count;
  }
  return count;
}

LocalMinimumCheck check_local_minimum(const Ocp& ocp, const OcpInput& in,
                                      const Eigen::Ref<const Eigen::VectorXd>& mu,
                                      double active_tol) {
  const int nv = ocp.num_variables(), nc = ocp.num_constraints();
  const Eigen::MatrixXd& A = ocp.constraint_matrix();
  Eigen::VectorXd lower(nc), upper(nc), gradient(nv);
  ocp.constraint_bounds(in, lower, upper);
  const Eigen::VectorXd values = A * mu;
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  ocp.cost_gradient(in, mu, ws, gradient);

  // active rows, with +1 for a lower bound and -1 for an upper one
  std::vector<int> rows, sides;
  for (int r = 0; r < nc; ++r) {
    const bool at_lower = values(r) - lower(r) <= active_tol;
    const bool at_upper = upper(r) - values(r) <= active_tol;
    if (at_lower || at_upper) {
      rows.push_back(r);
      sides.push_back(at_lower ? 1 : -1);
    }
  }
  LocalMinimumCheck check;
  check.active = static_cast<int>(rows.size());
  Eigen::MatrixXd active(check.active, nv);
  for (int i = 0; i < check.active; ++i) active.row(i) = A.row(rows[i]);

  // first order: grad = A_act^T y, y >= 0 at lower bounds, y <= 0 at upper ones
  Eigen::VectorXd residual = gradient;
  Eigen::MatrixXd null_space = Eigen::MatrixXd::Identity(nv, nv);
  if (check.active > 0) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(active.transpose());
    const Eigen::VectorXd y = qr.solve(gradient);
    residual -= active.transpose() * y;
    const double y_scale = std::max(1.0, y.lpNorm<Eigen::Infinity>());
    for (int i = 0; i < check.active; ++i) check.wrong_signs += sides[i] * y(i) < -1e-9 * y_scale;
    const Eigen::MatrixXd Q = qr.householderQ();
    null_space = Q.rightCols(nv - qr.rank());
  }
  check.stationarity =
      residual.lpNorm<Eigen::Infinity>() / std::max(1.0, gradient.lpNorm<Eigen::Infinity>());

  // second order: central differences of the analytic gradient
  Eigen::MatrixXd hessian(nv, nv);
  Eigen::VectorXd x = mu, g_plus(nv), g_minus(nv);
  for (int j = 0; j < nv; ++j) {
    const double h = 1e-5 * std::max(1.0, std::abs(mu(j)));
    x(j) = mu(j) + h;
    ocp.cost_gradient(in, x, ws, g_plus);
    x(j) = mu(j) - h;
    ocp.cost_gradient(in, x, ws, g_minus);
    x(j) = mu(j);
    hessian.col(j) = (g_plus - g_minus) / (2 * h);
  }
  const Eigen::MatrixXd reduced =
      null_space.transpose() * (0.5 * (hessian + hessian.transpose())) * null_space;
  check.min_reduced_eigenvalue =
      reduced.size() == 0
          ? 1.0
          : Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(reduced).eigenvalues()(0);
  return check;
}

}  // namespace ppfc::reference
