// SqpSolver::solve_fixed_segments against two reference solvers, IPOPT and
// NLopt's SLSQP, on the same inner problem (14). Seeded random instances with
// the path's normals near the tool axis; a third of them pressed against the
// position limits and a third against shrunk velocity limits, so that
// (14b,c) is active at many optima.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "ppfc/sqp_solver.hpp"
#include "random_instances.hpp"
#include "reference_solvers.hpp"
#include "test_support.hpp"

namespace ppfc {
namespace {

constexpr unsigned kInstances = 72;
constexpr double kActiveTol = 1e-9;  // a row this close to a bound is active
constexpr double kClampTol = 1e-7;   // m: lambda this close to 0 or dp_k sits on the clamp

SolverOptions generous_options() {
  SolverOptions o;
  o.max_sqp_iterations = 200;
  o.max_qp_iterations = 1000;
  o.step_tolerance = 1e-10;
  o.decrease_tolerance = 1e-15;
  // no time cap: SqpSolver counts time from the start of solve(), which
  // solve_fixed_segments alone never sets, so a finite cap such as 10 s stops
  // it before its first step (SolveFixedSegmentsTimeLimit below)
  o.time_limit_s = std::numeric_limits<double>::infinity();
  return o;
}

test::RandomInstance make_instance(unsigned seed) {
  test::InstanceOptions options;
  options.limits = static_cast<test::LimitScenario>(seed % 3);
  options.max_normal_tilt = 0.3;  // rad
  return test::random_instance(seed, options);
}

// stages whose tool position sits where (7) clamps lambda on a curving
// segment: there the cost is continuous but its gradient jumps, and no
// gradient-based solver (ours, IPOPT, SLSQP) has a KKT point to find
int stages_on_normal_clamp(const Ocp& ocp, const OcpInput& in,
                           const Eigen::Ref<const Eigen::VectorXd>& mu) {
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  ocp.predict(in, mu, ws);
  int count = 0;
  for (int i = 0; i < ocp.horizon(); ++i) {
    forward_kinematics(ocp.model(), ws.q.col(i), ws.kin[i]);
    ws.forget_kinematics();
    const int k = in.k_hat(i);
    const double lambda = ocp.path().segment_coordinate(k, ws.kin[i].p);
    const bool curving = ocp.path().rotation_angle(k) != 0.0;
    if (curving &&
        (std::abs(lambda) < kClampTol || std::abs(lambda - ocp.path().length(k)) < kClampTol)) {
      ++count;
    }
  }
  return count;
}

// what one instance gave: ours, IPOPT's and SLSQP's solutions
struct Outcome {
  unsigned seed = 0;
  test::LimitScenario scenario = test::LimitScenario::none;
  SolveStatus status = SolveStatus::failed;
  int sqp_iterations = 0, qp_iterations = 0;
  double cost = 0.0, violation = 0.0;
  int active = 0;
  bool smooth = true;  // no stage on a clamp of (7) at ours or IPOPT's solution
  bool slsqp_on_clamp = false;
  double scale = 1.0;  // for relative gaps
  reference::ReferenceResult ipopt, slsqp;
  // where the costs differ: IPOPT restarted from our solution, and the
  // optimality conditions at both solutions, to tell a stop short of a KKT
  // point from another local minimum of this non-convex problem
  double ipopt_from_ours = 0.0;
  reference::LocalMinimumCheck ours_check, ipopt_check;
  bool other_local_minimum = false;

  double gap_ipopt() const { return (cost - ipopt.cost) / scale; }
  double gap_slsqp() const { return (cost - slsqp.cost) / scale; }
  double slsqp_vs_ipopt() const { return (slsqp.cost - ipopt.cost) / scale; }
};

Outcome run_instance(unsigned seed) {
  Outcome out;
  out.seed = seed;
  test::RandomInstance t = make_instance(seed);
  out.scenario = static_cast<test::LimitScenario>(seed % 3);

  SqpSolver solver(t.ocp, generous_options());
  Eigen::VectorXd mu = t.mu;
  out.status = solver.solve_fixed_segments(t.input, mu);
  out.sqp_iterations = solver.stats().sqp_iterations;
  out.qp_iterations = solver.stats().qp_iterations;
  OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
  out.cost = t.ocp.cost(t.input, mu, ws);
  out.violation = solver.constraint_violation(t.input, mu);
  out.active = reference::active_constraint_count(t.ocp, t.input, mu, kActiveTol);

  out.ipopt = reference::solve_with_ipopt(t.ocp, t.input, t.mu);
  out.slsqp = reference::solve_with_slsqp(t.ocp, t.input, t.mu);
  out.smooth = stages_on_normal_clamp(t.ocp, t.input, mu) == 0 &&
               stages_on_normal_clamp(t.ocp, t.input, out.ipopt.mu) == 0;
  out.slsqp_on_clamp = stages_on_normal_clamp(t.ocp, t.input, out.slsqp.mu) > 0;
  // the alignment term -k_a (n^T n_dt)^2 adds the constant -k_a h_p to (3);
  // gaps are relative to the cost without it (a sum of squares), floor 1
  const double offset = t.ocp.config().gains.k_a * t.ocp.horizon();
  out.scale = std::max(1.0, std::abs(out.ipopt.cost + offset));
  out.ipopt_from_ours = out.ipopt.cost;
  if (std::abs(out.gap_ipopt()) > 1e-6) {
    out.ipopt_from_ours = reference::solve_with_ipopt(t.ocp, t.input, mu).cost;
    out.ours_check = reference::check_local_minimum(t.ocp, t.input, mu, kActiveTol);
    out.ipopt_check = reference::check_local_minimum(t.ocp, t.input, out.ipopt.mu, kActiveTol);
    out.other_local_minimum = out.ours_check.strict_local_minimum() &&
                              out.ipopt_check.strict_local_minimum() &&
                              (mu - out.ipopt.mu).lpNorm<Eigen::Infinity>() > 1e-6;
  }
  return out;
}

void print_table(const std::vector<Outcome>& outcomes) {
  std::printf(
      "seed limits   smooth | ours: status it qp active cost | IPOPT: status it | "
      "SLSQP: status evals | gap IPOPT, gap SLSQP, IPOPT from ours\n");
  for (const Outcome& o : outcomes) {
    std::printf(
        "%3u %-8s %d | %-15s %3d %4d %2d %+.10e | %-26s %3d | %-16s %4d | %+.1e %+.1e %+.1e\n",
        o.seed, test::to_string(o.scenario), o.smooth, to_string(o.status), o.sqp_iterations,
        o.qp_iterations, o.active, o.cost, o.ipopt.status.c_str(), o.ipopt.iterations,
        o.slsqp.status.c_str(), o.slsqp.iterations, o.gap_ipopt(), o.gap_slsqp(),
        (o.ipopt_from_ours - o.ipopt.cost) / o.scale);
  }
}

std::string describe(const reference::LocalMinimumCheck& c) {
  std::ostringstream s;
  s << c.active << " active, stationarity " << c.stationarity << ", " << c.wrong_signs
    << " wrong-signed multipliers, smallest reduced Hessian eigenvalue "
    << c.min_reduced_eigenvalue;
  return s.str();
}

// ours within 1e-6 of IPOPT's cost wherever the optimum is smooth and unique
void expect_ipopt_agreement(const std::vector<Outcome>& outcomes) {
  int matched = 0, other_minima = 0;
  double worst = 0.0;
  for (const Outcome& o : outcomes) {
    if (!o.smooth) continue;  // no KKT point to agree on; counted below
    if (o.other_local_minimum) {
      // both solutions pass the first- and second-order conditions: the
      // problem is non-convex, and neither solver is wrong
      ++other_minima;
      std::printf("seed %u: ours %.10e and IPOPT %.10e are both strict local minima\n", o.seed,
                  o.cost, o.ipopt.cost);
      continue;
    }
    EXPECT_TRUE(o.ipopt.converged) << "seed " << o.seed << ": IPOPT " << o.ipopt.status;
    EXPECT_TRUE(usable(o.status)) << "seed " << o.seed << ": " << to_string(o.status);
    worst = std::max(worst, std::abs(o.gap_ipopt()));
    const bool match = std::abs(o.gap_ipopt()) <= 1e-6;
    matched += match;
    EXPECT_TRUE(match) << "seed " << o.seed << " (" << test::to_string(o.scenario)
                       << "): relative gap " << o.gap_ipopt() << "; ours " << o.cost << " ("
                       << to_string(o.status) << ", " << o.sqp_iterations << " SQP iterations; "
                       << describe(o.ours_check) << "), IPOPT " << o.ipopt.cost << " ("
                       << o.ipopt.status << ", " << o.ipopt.iterations << " iterations; "
                       << describe(o.ipopt_check) << "), IPOPT restarted from ours "
                       << o.ipopt_from_ours;
  }
  std::printf(
      "%d of %u instances match IPOPT to 1e-6, %d other local minima; largest relative "
      "cost gap to IPOPT %.3g\n",
      matched, kInstances, other_minima, worst);
  EXPECT_GE(matched, 50);
  EXPECT_LE(other_minima, static_cast<int>(kInstances) / 10);
}

// (14b,c) to 1e-9 at every solution of ours
void expect_limits_hold(const std::vector<Outcome>& outcomes) {
  for (const Outcome& o : outcomes) EXPECT_LE(o.violation, 1e-9) << "seed " << o.seed;
}

// the instance set exercises the constraints
void expect_active_constraints(const std::vector<Outcome>& outcomes) {
  int with_active = 0;
  for (const Outcome& o : outcomes) with_active += o.smooth && o.active > 0;
  std::printf("%d compared instances have a constraint within %.0e of its bound at our solution\n",
              with_active, kActiveTol);
  EXPECT_GE(with_active, 20);
}

void expect_slsqp_agreement(const std::vector<Outcome>& outcomes) {
  // SLSQP is the looser reference: where it and IPOPT disagree it stopped
  // early or found another local minimum, and it is only reported
  int compared = 0;
  double worst = 0.0;
  for (const Outcome& o : outcomes) {
    if (!o.smooth) continue;
    EXPECT_LE(o.slsqp.constraint_violation, 1e-9) << "seed " << o.seed;
    if (std::abs(o.slsqp_vs_ipopt()) > 1e-5 || o.slsqp_on_clamp) {
      std::printf("seed %u: SLSQP (%s%s) and IPOPT differ by %.2e, not compared\n", o.seed,
                  o.slsqp.status.c_str(), o.slsqp_on_clamp ? ", on a clamp of (7)" : "",
                  o.slsqp_vs_ipopt());
      continue;
    }
    ++compared;
    worst = std::max(worst, std::abs(o.gap_slsqp()));
    EXPECT_LE(std::abs(o.gap_slsqp()), 1e-5)
        << "seed " << o.seed << ": ours " << o.cost << ", SLSQP " << o.slsqp.cost << " ("
        << o.slsqp.status << ")";
  }
  std::printf("%d instances compared, largest relative cost gap to SLSQP %.3g\n", compared, worst);
}

void expect_few_non_smooth(const std::vector<Outcome>& outcomes) {
  // where the optimum sits on a clamp of (7) the solvers only get close;
  // report those and keep them a minority
  int clamped = 0;
  for (const Outcome& o : outcomes) {
    if (o.smooth) continue;
    ++clamped;
    std::printf(
        "seed %u on a clamp of (7): ours %.10e (%s, %d SQP iterations), IPOPT %.10e "
        "(%s), SLSQP %.10e (%s)\n",
        o.seed, o.cost, to_string(o.status), o.sqp_iterations, o.ipopt.cost, o.ipopt.status.c_str(),
        o.slsqp.cost, o.slsqp.status.c_str());
  }
  EXPECT_LE(clamped, static_cast<int>(kInstances) / 4);
}

// one test, so that the solves run once per process (ctest runs each test in
// its own); each check names the seeds that broke it
TEST(SolverReference, SqpMatchesIpoptAndSlsqpOnRandomInstances) {
  std::vector<Outcome> outcomes;
  for (unsigned seed = 1; seed <= kInstances; ++seed) outcomes.push_back(run_instance(seed));
  print_table(outcomes);
  expect_limits_hold(outcomes);
  expect_ipopt_agreement(outcomes);
  expect_slsqp_agreement(outcomes);
  expect_active_constraints(outcomes);
  expect_few_non_smooth(outcomes);
}

TEST(SolveFixedSegmentsTimeLimit, CountsFromItsOwnStart) {
  // a 10 s cap must leave room for the first SQP iteration when
  // solve_fixed_segments is called directly (step 4 of Algorithm 2 alone)
  test::RandomInstance t = make_instance(3);
  SolverOptions options = generous_options();
  options.time_limit_s = 10.0;
  SqpSolver solver(t.ocp, options);
  Eigen::VectorXd mu = t.mu;
  const SolveStatus status = solver.solve_fixed_segments(t.input, mu);
  EXPECT_NE(status, SolveStatus::time_limit)
      << "after " << solver.stats().sqp_iterations << " SQP iterations";
  EXPECT_GT(solver.stats().sqp_iterations, 0);
}

}  // namespace
}  // namespace ppfc
