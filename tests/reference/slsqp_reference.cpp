// NLopt's SLSQP (and CCSAQ) on (14): see reference_solvers.hpp.

#include <chrono>
#include <exception>
#include <nlopt.hpp>
#include <string>
#include <vector>

#include "reference_solvers.hpp"

namespace ppfc::reference {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// data handed through NLopt's void* to the callbacks below
struct SlsqpProblem {
  const Ocp& ocp;
  const OcpInput& in;
  OcpWorkspace ws;
  Eigen::VectorXd lower, upper, gradient;
  int evaluations = 0;
};

double slsqp_cost(unsigned n, const double* x, double* grad, void* data) {
  auto& p = *static_cast<SlsqpProblem*>(data);
  ++p.evaluations;
  const Eigen::Map<const Eigen::VectorXd> mu(x, n);
  if (grad == nullptr) return p.ocp.cost(p.in, mu, p.ws);
  const double f = p.ocp.cost_gradient(p.in, mu, p.ws, p.gradient);
  Eigen::Map<Eigen::VectorXd>(grad, n) = p.gradient;
  return f;
}

// (14b,c) as c(mu) <= 0: rows [A mu - upper; lower - A mu], gradient row-major
void slsqp_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  auto& p = *static_cast<SlsqpProblem*>(data);
  const Eigen::MatrixXd& A = p.ocp.constraint_matrix();
  const Eigen::Index nc = A.rows();
  const Eigen::VectorXd values = A * Eigen::Map<const Eigen::VectorXd>(x, n);
  Eigen::Map<Eigen::VectorXd> c(result, m);
  c.head(nc) = values - p.upper;
  c.tail(nc) = p.lower - values;
  if (grad == nullptr) return;
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> G(grad, m, n);
  G.topRows(nc) = A;
  G.bottomRows(nc) = -A;
}

const char* to_string(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    default:
      return "other NLopt result";
  }
}

}  // namespace

ReferenceResult solve_with_slsqp(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 const SlsqpOptions& options) {
  return solve_with_nlopt(ocp, in, mu0, NloptAlgorithm::slsqp, options);
}

ReferenceResult solve_with_nlopt(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 NloptAlgorithm algorithm, const SlsqpOptions& options) {
  const int nv = ocp.num_variables(), nc = ocp.num_constraints();
  SlsqpProblem problem{ocp,
                       in,
                       OcpWorkspace(ocp.dof(), ocp.horizon()),
                       Eigen::VectorXd(nc),
                       Eigen::VectorXd(nc),
                       Eigen::VectorXd(nv)};
  ocp.constraint_bounds(in, problem.lower, problem.upper);

  nlopt::opt opt(algorithm == NloptAlgorithm::slsqp ? nlopt::LD_SLSQP : nlopt::LD_CCSAQ,
                 static_cast<unsigned>(nv));
  opt.set_min_objective(slsqp_cost, &problem);
  opt.add_inequality_mconstraint(slsqp_constraints, &problem,
                                 std::vector<double>(2 * nc, options.constraint_tol));
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_maxeval(options.max_evaluations);
  opt.set_maxtime(options.max_time_s);

  ReferenceResult result;
  std::vector<double> x(mu0.data(), mu0.data() + nv);
  double f = 0.0;
  const double start = now_s();
  // NLopt throws for negative results; x holds its last point either way
  try {
    const nlopt::result r = opt.optimize(x, f);
    result.status = to_string(r);
    result.converged = r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED;
  } catch (const nlopt::roundoff_limited&) {
    result.status = "ROUNDOFF_LIMITED";
  } catch (const std::exception& e) {
    result.status = std::string("FAILURE: ") + e.what();
  }
  result.time_s = now_s() - start;

  result.mu = Eigen::Map<const Eigen::VectorXd>(x.data(), nv);
  result.iterations = problem.evaluations;
  result.cost = ocp.cost(in, result.mu, problem.ws);
  result.constraint_violation = constraint_violation(ocp, in, result.mu);
  return result;
}

}  // namespace ppfc::reference
