#pragma once

#include <Eigen/Core>

namespace ppfc {

// time_limit: stopped before an active-set iteration that would have started
// past the time limit (set_time_limit); x is not a solution
enum class QpStatus { optimal, infeasible, iteration_limit, not_convex, time_limit };

// seconds on a monotonic clock (SqpSolver's steady_clock_s unless a test
// injects another)
using Clock = double (*)();
// What the caller guarantees is the same as in the previous solve():
// rows: A (its row norms and nonzeros are kept); factor_and_rows: H and A
// (the Cholesky factor too)
enum class QpReuse { none, rows, factor_and_rows };

// The nonzeros of a dense m x n matrix, row by row, in buffers sized for a
// full one (so set() never allocates). The application's constraint rows
// (joint predictions, (14b,c)) have at most h_p nonzeros of n h_p, and A x
// this way costs a tenth of the dense product.
class SparseRows {
 public:
  SparseRows(int m, int n);
  void set(const Eigen::Ref<const Eigen::MatrixXd>& A);
  double row_dot(int row, const Eigen::Ref<const Eigen::VectorXd>& x) const;
  void multiply(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;
  // out -= A^T y, visiting only the rows where y is not zero (a QP's
  // multipliers: its active constraints)
  void subtract_transposed(const Eigen::Ref<const Eigen::VectorXd>& y,
                           Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  Eigen::VectorXi start_, column_;
  Eigen::VectorXd value_;
};
const char* to_string(QpStatus status);

// Dense strictly convex QP with two-sided linear inequalities:
//
//   min 0.5 x^T H x + g^T x   s.t.   lower <= A x <= upper
//
// (entries of lower/upper may be -inf/+inf). Sized once for (n, m); solve()
// never allocates. See qp_solver.cpp for the method and why it was chosen
// (its active-set updates are in qp_active_set.cpp).
class QpSolver {
 public:
  QpSolver(int n, int m);

  // H: n x n symmetric positive definite; A: m x n. Returns optimal only when
  // every inequality holds to within the solver's tolerance.
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper, int max_iterations = 500,
                 QpReuse reuse = QpReuse::none);

  const Eigen::VectorXd& x() const { return x_; }
  // one multiplier per row of A: H x + g = A^T y, with y_i >= 0 where the
  // lower bound is active, y_i <= 0 where the upper bound is, 0 otherwise
  const Eigen::VectorXd& multipliers() const { return y_; }
  int iterations() const { return iterations_; }
  int active_count() const { return active_count_; }

  // the next solve() starts without the previous active set
  void clear_warm_start();

  // the next solve()s end as QpStatus::time_limit rather than start an
  // active-set iteration after end_s on clock (a null clock: no limit, the
  // default). A QP whose unconstrained minimum is feasible is never cut.
  void set_time_limit(Clock clock, double end_s) {
    clock_ = clock;
    end_s_ = end_s;
  }

  // H's factor, formed ahead of the solve()s with QpReuse::factor_and_rows
  // for the same H and A (the preparation of a real-time iteration); false
  // when H is not positive definite. What an active-set step needs of the
  // factor, L^{-T} (about a third of a preparation's work when formed), is
  // formed here when with_inverse, else by the first of those solve()s that
  // makes a constraint active, and kept for the others
  bool prepare(const Eigen::Ref<const Eigen::MatrixXd>& H,
               const Eigen::Ref<const Eigen::MatrixXd>& A, bool with_inverse = true);

 private:
  bool factor_ready_ = false;  // J = L^{-T} formed for this solve
  bool factored_ = false;      // L holds a solve's H
  bool prepared_ = false;      // J0_ = L^{-T} for the L held (prepare())
  bool keep_inverse_ = false;  // L is prepare()'s: J0_ keeps L^{-T} once formed
  bool rows_ready_ = false;    // row_norm_ and sparse_ hold a solve's A
  int n_, m_;
  Eigen::VectorXd x_, y_;
  int iterations_ = 0;
  int active_count_ = 0;
  // implementation workspace follows
  enum class AddOutcome { added, skipped, infeasible, iteration_limit, time_limit };
  Clock clock_ = nullptr;
  double end_s_ = 0.0;
  using MatrixRef = Eigen::Ref<const Eigen::MatrixXd>;
  using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

  bool factorise(const MatrixRef& H, const MatrixRef& A, QpReuse reuse);
  QpStatus add_violated(const MatrixRef& H, const VectorRef& g, const MatrixRef& A,
                        int max_iterations);
  void inverse_transposed_factor();
  bool normalise_rows(const VectorRef& lower, const VectorRef& upper);
  double slack(int row, int side) const;
  double tolerance(int row, int side, double x_norm) const;
  bool violated(int row, int side) const;
  bool most_violated(int& row, int& side);
  AddOutcome add_constraint(const MatrixRef& A, int row, int side, int max_iterations);
  void step_directions(const MatrixRef& A, int row, int side);
  void append_active(int row, int side, double multiplier);
  void remove_active(int k);
  void restore_active();
  void polish(const MatrixRef& H, const VectorRef& g);
  void write_multipliers();

  Eigen::MatrixXd L_;   // H = L L^T, in the lower triangle
  Eigen::MatrixXd J_;   // L^{-T} Q, with L^{-1} N = Q [R; 0]
  Eigen::MatrixXd J0_;  // L^{-T}, when prepared_
  Eigen::MatrixXd R_;   // upper triangular, top-left q_ x q_ in use
  SparseRows sparse_;   // A's nonzeros, with L and row_norm_
  // per row: 1 / |a_i|, the bounds / |a_i|, |a_i|, a_i x
  Eigen::VectorXd inv_norm_, lower_s_, upper_s_, row_norm_, ax_;
  Eigen::VectorXd np_, d_, z_, r_, u_, grad_;  // per variable or active slot
  Eigen::VectorXi row_state_;                  // 0 free, +-1 side active, 2 zero row
  Eigen::VectorXi active_row_, active_side_;   // active set, in R's column order
  Eigen::VectorXi warm_row_, warm_side_;       // last optimal active set
  int q_ = 0;
  int warm_count_ = 0;
};

}  // namespace ppfc
