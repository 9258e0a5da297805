// IPOPT on (14): see reference_solvers.hpp.

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "reference_solvers.hpp"

namespace ppfc::reference {

namespace {

using Ipopt::Index;
using Ipopt::Number;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* to_string(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "other IPOPT failure";
  }
}

// (14) as an IPOPT TNLP: variables mu (free), constraints g(mu) = A mu with
// bounds [lower, upper]; A is constant, so its nonzeros are listed once
class OcpTnlp : public Ipopt::TNLP {
 public:
  OcpTnlp(const Ocp& ocp, const OcpInput& in, const Eigen::Ref<const Eigen::VectorXd>& mu0,
          bool gauss_newton)
      : ocp_(ocp),
        in_(in),
        mu0_(mu0),
        gauss_newton_(gauss_newton),
        ws_(ocp.dof(), ocp.horizon()),
        lower_(ocp.num_constraints()),
        upper_(ocp.num_constraints()),
        gradient_(ocp.num_variables()),
        solution_(mu0) {
    ocp_.constraint_bounds(in_, lower_, upper_);
    const Eigen::MatrixXd& A = ocp_.constraint_matrix();
    for (Index r = 0; r < A.rows(); ++r) {
      for (Index c = 0; c < A.cols(); ++c) {
        if (A(r, c) == 0.0) continue;
        jac_rows_.push_back(r);
        jac_cols_.push_back(c);
      }
    }
  }

  const Eigen::VectorXd& solution() const { return solution_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = ocp_.num_variables();
    m = ocp_.num_constraints();
    nnz_jac_g = static_cast<Index>(jac_rows_.size());
    nnz_h_lag = gauss_newton_ ? n * (n + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::fill(x_l, x_l + n, -1e19);  // IPOPT's default "no bound"
    std::fill(x_u, x_u + n, 1e19);
    Eigen::Map<Eigen::VectorXd>(g_l, m) = lower_;
    Eigen::Map<Eigen::VectorXd>(g_u, m) = upper_;
    return true;
  }

  bool get_constraints_linearity(Index m, LinearityType* types) override {
    std::fill(types, types + m, LINEAR);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // only the primal start is given
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = mu0_;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = ocp_.cost(in_, Eigen::Map<const Eigen::VectorXd>(x, n), ws_);
    return std::isfinite(f);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const double f =
        ocp_.cost_gradient(in_, Eigen::Map<const Eigen::VectorXd>(x, n), ws_, gradient_);
    Eigen::Map<Eigen::VectorXd>(grad, n) = gradient_;
    return std::isfinite(f);
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m).noalias() =
        ocp_.constraint_matrix() * Eigen::Map<const Eigen::VectorXd>(x, n);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      std::copy(jac_rows_.begin(), jac_rows_.end(), rows);
      std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
      return true;
    }
    for (Index e = 0; e < nele; ++e) {
      values[e] = ocp_.constraint_matrix()(jac_rows_[e], jac_cols_[e]);
    }
    return true;
  }

  // the Lagrangian's Hessian is the cost's (the constraints are linear);
  // dense lower triangle, row by row
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (!gauss_newton_) return false;
    Index e = 0;
    if (values == nullptr) {
      for (Index r = 0; r < n; ++r) {
        for (Index c = 0; c <= r; ++c, ++e) {
          rows[e] = r;
          cols[e] = c;
        }
      }
      return true;
    }
    hessian_.resize(n, n);
    ocp_.cost_gradient(in_, Eigen::Map<const Eigen::VectorXd>(x, n), ws_, gradient_, &hessian_);
    for (Index r = 0; r < n; ++r) {
      for (Index c = 0; c <= r; ++c, ++e) values[e] = obj_factor * hessian_(r, c);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  const Ocp& ocp_;
  const OcpInput& in_;
  Eigen::VectorXd mu0_;
  bool gauss_newton_;
  OcpWorkspace ws_;
  Eigen::VectorXd lower_, upper_, gradient_, solution_;
  Eigen::MatrixXd hessian_;
  std::vector<Index> jac_rows_, jac_cols_;
};

void set_ipopt_options(Ipopt::OptionsList& o, const IpoptOptions& options) {
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options.tol);
  o.SetNumericValue("acceptable_tol", options.acceptable_tol);
  o.SetNumericValue("constr_viol_tol", options.constr_viol_tol);
  o.SetNumericValue("acceptable_constr_viol_tol", options.constr_viol_tol);
  o.SetNumericValue("dual_inf_tol", 1e-8);
  o.SetNumericValue("compl_inf_tol", 1e-10);
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetNumericValue("max_cpu_time", options.max_cpu_time_s);
  // the limits exactly as given: IPOPT relaxes bounds by 1e-8 by default
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  if (options.hessian == IpoptHessian::limited_memory) {
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetIntegerValue("limited_memory_max_history", 20);
  } else {
    o.SetStringValue("hessian_approximation", "exact");
  }
}

}  // namespace

ReferenceResult solve_with_ipopt(const Ocp& ocp, const OcpInput& in,
                                 const Eigen::Ref<const Eigen::VectorXd>& mu0,
                                 const IpoptOptions& options) {
  Ipopt::SmartPtr<OcpTnlp> nlp =
      new OcpTnlp(ocp, in, mu0, options.hessian == IpoptHessian::gauss_newton);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  set_ipopt_options(*app->Options(), options);

  ReferenceResult result;
  const double start = now_s();
  Ipopt::ApplicationReturnStatus status = app->Initialize("");  // "": no ipopt.opt file
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  result.time_s = now_s() - start;

  result.mu = nlp->solution();
  result.status = to_string(status);
  result.converged = status == Ipopt::Solve_Succeeded;
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  result.cost = ocp.cost(in, result.mu, ws);
  result.constraint_violation = constraint_violation(ocp, in, result.mu);
  return result;
}

}  // namespace ppfc::reference
