#pragma once

// Reference solvers for the inner problem (14): the cost (3) for the fixed
// segment sequence in.k_hat, its analytic gradient, and the joint limits
// (14b,c) as lower <= A mu <= upper -- exactly what
// SqpSolver::solve_fixed_segments solves, handed to IPOPT and to NLopt's
// SLSQP. They allocate freely: they check the real-time solver, they are not
// part of it.

#include <Eigen/Core>
#include <string>

#include "ppfc/ocp.hpp"

namespace ppfc::reference {

struct ReferenceResult {
  Eigen::VectorXd mu;                 // the solver's final point
  double cost = 0.0;                  // Ocp::cost at mu
  bool converged = false;             // the solver met its own tolerances
  std::string status;                 // the solver's own return code, as text
  int iterations = 0;                 // IPOPT: iterations; SLSQP: cost evaluations
  double time_s = 0.0;                // wall clock
  double constraint_violation = 0.0;  // largest violation of (14b,c) at mu
};

// Either Hessian leaves IPOPT's KKT conditions, and so its answer, those of
// (14): only the path to them changes. The Gauss-Newton model (positive
// semidefinite, exact for the quadratic terms) takes 10-40 iterations to
// tol 1e-12; L-BFGS needs 100-200 and often stops at the acceptable level.
enum class IpoptHessian {
  gauss_newton,    // the model SqpSolver uses, Ocp::cost_gradient's hessian
  limited_memory,  // L-BFGS from the gradients only
};

struct IpoptOptions {
  double tol = 1e-12;
  double acceptable_tol = 1e-10;
  double constr_viol_tol = 1e-12;
  int max_iterations = 500;
  double max_cpu_time_s = 30.0;
  IpoptHessian hessian = IpoptHessian::gauss_newton;
};

// IPOPT from mu0 (interior point; no relaxation of the bounds)
ReferenceResult solve_with_ipopt(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 const IpoptOptions& options = {});

struct SlsqpOptions {
  double xtol_rel = 1e-12;
  double ftol_rel = 1e-12;
  double constraint_tol = 1e-12;  // per inequality row
  int max_evaluations = 20000;
  double max_time_s = 30.0;
};

// the gradient-based NLopt algorithms run on (14)
enum class NloptAlgorithm { slsqp, ccsaq };

// an NLopt algorithm from mu0, (14b,c) as one vector-valued inequality;
// the result's iterations are its cost evaluations
ReferenceResult solve_with_nlopt(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 NloptAlgorithm algorithm, const SlsqpOptions& options = {});

// NLopt's LD_SLSQP from mu0
ReferenceResult solve_with_slsqp(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 const SlsqpOptions& options = {});

// largest violation of lower <= A mu <= upper (0 when feasible)
double constraint_violation(const Ocp& ocp, const OcpInput& in,
                            const Eigen::Ref<const Eigen::VectorXd>& mu);

// rows of (14b,c) within tol of one of their bounds at mu
int active_constraint_count(const Ocp& ocp, const OcpInput& in,
                            const Eigen::Ref<const Eigen::VectorXd>& mu, double tol);

// First- and second-order conditions of (14) at mu, checked independently of
// any solver: multipliers of the active rows by least squares on the analytic
// gradient, and the Hessian by central differences of that gradient, reduced
// to the null space of the active rows.
struct LocalMinimumCheck {
  int active = 0;                       // rows within active_tol of a bound
  double stationarity = 0.0;            // ||grad - A_act^T y||_inf / max(1, ||grad||_inf)
  int wrong_signs = 0;                  // multipliers pulling off their bound
  double min_reduced_eigenvalue = 0.0;  // of Z^T H Z
  bool strict_local_minimum() const {
    return stationarity <= 1e-6 && wrong_signs == 0 && min_reduced_eigenvalue > 0.0;
  }
};
LocalMinimumCheck check_local_minimum(const Ocp& ocp, const OcpInput& in,
                                      const Eigen::Ref<const Eigen::VectorXd>& mu,
                                      double active_tol = 1e-9);

}  // namespace ppfc::reference
