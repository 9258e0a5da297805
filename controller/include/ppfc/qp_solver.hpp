#pragma once

#include <Eigen/Core>

namespace ppfc {

enum class QpStatus { optimal, infeasible, iteration_limit, not_convex };
const char* to_string(QpStatus status);

// Dense strictly convex QP with two-sided linear inequalities:
//
//   min 0.5 x^T H x + g^T x   s.t.   lower <= A x <= upper
//
// (entries of lower/upper may be -inf/+inf). Sized once for (n, m); solve()
// never allocates. See qp_solver.cpp for the method and why it was chosen.
class QpSolver {
 public:
  QpSolver(int n, int m);

  // H: n x n symmetric positive definite; A: m x n. Returns optimal only when
  // every inequality holds to within the solver's tolerance.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper, int max_iterations = 500);

  const Eigen::VectorXd& x() const { return x_; }
  // one multiplier per row of A: H x + g = A^T y, with y_i >= 0 where the
  // lower bound is active, y_i <= 0 where the upper bound is, 0 otherwise
  const Eigen::VectorXd& multipliers() const { return y_; }
  int iterations() const { return iterations_; }
  int active_count() const { return active_count_; }

  // the next solve() starts without the previous active set
  void clear_warm_start();

 private:
  int n_, m_;
  Eigen::VectorXd x_, y_;
  int iterations_ = 0;
  int active_count_ = 0;
  // implementation workspace follows
};

}  // namespace ppfc
