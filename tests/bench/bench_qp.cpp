// Time QpSolver::solve on application-like QPs: 7 joints, horizon 8 (n = 56),
// joint position and velocity limits over the horizon (m = 112), a
// Gauss-Newton Hessian of a tracking term plus input and input-rate weights.
// Each sequence drifts x0 and the target a little per control period, as the
// SQP sees it; cold start clears the previous active set before every solve.

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <random>
#include <vector>

#include "ppfc/qp_solver.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kDof = 7;
constexpr int kHorizon = 8;
constexpr int kN = kDof * kHorizon;
constexpr int kM = 2 * kN;
constexpr double kDt = 0.01;

struct Problem {
  MatrixXd H, A;
  VectorXd g, lower, upper;
};

// rows: q_i = q0 + i dt qd0 + dt^2 sum_j (i - j + 1/2) u_j, qd_i = qd0 + dt sum_j u_j
MatrixXd prediction_rows() {
  MatrixXd A = MatrixXd::Zero(kM, kN);
  for (int i = 0; i < kHorizon; ++i) {
    for (int j = 0; j <= i; ++j) {
      for (int k = 0; k < kDof; ++k) {
        A(i * kDof + k, j * kDof + k) = kDt * kDt * (i - j + 0.5);
        A(kN + i * kDof + k, j * kDof + k) = kDt;
      }
    }
  }
  return A;
}

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed), A_(prediction_rows()) {
    q0_ = 2.8 * uniform(kDof);
    qd0_ = uniform(kDof);
    target_ = 60.0 * normal(kN);
    for (int i = 0; i < kHorizon; ++i) jac_.push_back(MatrixXd(normal(3 * kDof)).reshaped(3, kDof));
  }

  // the next control period's QP
  void next(Problem& p) {
    q0_ = (q0_ + 0.01 * uniform(kDof)).cwiseMax(-2.95).cwiseMin(2.95);
    qd0_ = (qd0_ + 0.02 * uniform(kDof)).cwiseMax(-1.4).cwiseMin(1.4);
    target_ += 0.5 * normal(kN);
    // Gauss-Newton tracking term k_d |J_i q_i|^2, input k_u |u|^2, rate k_du |u_i - u_{i-1}|^2
    p.H = 6e-2 * MatrixXd::Identity(kN, kN);
    for (int i = 0; i < kHorizon; ++i) {
      const MatrixXd rows = jac_[i] * A_.middleRows(i * kDof, kDof);
      p.H += 8e4 * rows.transpose() * rows;
      if (i > 0) {
        for (int k = 0; k < kDof; ++k) {
          const int a = i * kDof + k;
          const int b = a - kDof;
          p.H(a, a) += 1.0;
          p.H(b, b) += 1.0;
          p.H(a, b) -= 1.0;
          p.H(b, a) -= 1.0;
        }
      }
    }
    p.g = -p.H * target_;
    p.A = A_;
    // limits |q| <= 3 rad, |qd| <= 1.5 rad/s minus the free response
    p.lower.resize(kM);
    p.upper.resize(kM);
    for (int i = 0; i < kHorizon; ++i) {
      for (int k = 0; k < kDof; ++k) {
        const double q_free = q0_[k] + (i + 1) * kDt * qd0_[k];
        p.lower[i * kDof + k] = -3.0 - q_free;
        p.upper[i * kDof + k] = 3.0 - q_free;
        p.lower[kN + i * kDof + k] = -1.5 - qd0_[k];
        p.upper[kN + i * kDof + k] = 1.5 - qd0_[k];
      }
    }
  }

 private:
  VectorXd uniform(int n) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = std::uniform_real_distribution<double>(-1, 1)(rng_);
    return v;
  }
  VectorXd normal(int n) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = std::normal_distribution<double>()(rng_);
    return v;
  }

  std::mt19937 rng_;
  MatrixXd A_;
  VectorXd q0_, qd0_, target_;
  std::vector<MatrixXd> jac_;
};

struct Samples {
  std::vector<double> wall_us, cpu_us;
  long iterations = 0;
  long active = 0;
  int optimal = 0;
};

double cpu_now_us() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

// median, p99 and max of sorted samples
void print_quantiles(const char* what, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  const auto at = [&](double f) { return us[static_cast<size_t>(f * (us.size() - 1))]; };
  std::printf("  %s median %6.1f us  p99 %6.1f us  max %7.1f us", what, at(0.5), at(0.99),
              us.back());
}

void print(const char* name, Samples& s) {
  const double count = static_cast<double>(s.wall_us.size());
  std::printf("%-5s %zu solves, %d optimal, %.2f iterations, %.2f active\n", name, s.wall_us.size(),
              s.optimal, s.iterations / count, s.active / count);
  print_quantiles("wall", s.wall_us);
  std::printf("\n");
  print_quantiles("cpu ", s.cpu_us);
  std::printf("\n");
}

void time_solve(ppfc::QpSolver& solver, const Problem& p, Samples& s, bool record) {
  const double cpu_start = cpu_now_us();
  const auto start = std::chrono::steady_clock::now();
  const ppfc::QpStatus status = solver.solve(p.H, p.g, p.A, p.lower, p.upper);
  const auto stop = std::chrono::steady_clock::now();
  const double cpu_stop = cpu_now_us();
  if (!record) return;
  s.wall_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  s.cpu_us.push_back(cpu_stop - cpu_start);
  s.optimal += status == ppfc::QpStatus::optimal;
  s.iterations += solver.iterations();
  s.active += solver.active_count();
}

}  // namespace

int main() {
  constexpr int kSequences = 20;
  constexpr int kSteps = 200;
  Samples cold, warm, unconstrained;
  Problem p;
  for (int seq = 0; seq < kSequences; ++seq) {
    Generator gen(100 + seq);
    ppfc::QpSolver cold_solver(kN, kM), warm_solver(kN, kM);
    for (int step = 0; step < kSteps; ++step) {
      gen.next(p);
      // the first period has no warm start yet: not recorded
      cold_solver.clear_warm_start();
      time_solve(cold_solver, p, cold, step > 0);
      time_solve(warm_solver, p, warm, step > 0);
      // the fixed cost (Cholesky, J = L^{-T}, one scan) on the same H, A
      p.lower.setConstant(-std::numeric_limits<double>::infinity());
      p.upper.setConstant(std::numeric_limits<double>::infinity());
      time_solve(cold_solver, p, unconstrained, step > 0);
    }
  }
  std::printf("QpSolver, n = %d, m = %d, %d sequences of %d control periods\n", kN, kM, kSequences,
              kSteps);
  print("cold", cold);
  print("warm", warm);
  print("no active constraint", unconstrained);
  return 0;
}
