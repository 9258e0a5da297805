// ppfc-bench's check of a cost gap (tests/bench/gap_check.hpp): the
// independent cost agrees with Ocp::cost, the NNLS multipliers are those of
// small known problems, a minimum IPOPT found is certified (small KKT
// residuals, positive semidefinite reduced Hessian, CCSAQ stays there) and a
// point moved off it is flagged (large stationarity residual, CCSAQ moves
// downhill, verdict "ours not stationary").

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "gap_check.hpp"
#include "instance_dump.hpp"
#include "ppfc/sqp_solver.hpp"
#include "random_instances.hpp"
#include "reference_solvers.hpp"
#include "solver_trace.hpp"
#include "temp_files.hpp"

namespace ppfc {
namespace {

test::RandomInstance make_instance(unsigned seed) {
  test::InstanceOptions options;
  options.limits = static_cast<test::LimitScenario>(seed % 3);
  options.max_normal_tilt = 0.3;  // rad
  return test::random_instance(seed, options);
}

TEST(GapCheck, IndependentCostAgreesWithOcp) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const test::RandomInstance t = make_instance(seed);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    const double cost = t.ocp.cost(t.input, t.mu, ws);
    const double independent = bench::independent_cost(t.ocp, t.input, t.mu);
    EXPECT_NEAR(independent, cost, 1e-11 * std::max(1.0, std::abs(cost))) << "seed " << seed;
  }
}

TEST(GapCheck, IndependentCostAtReferenceNormals) {
  OcpConfig config;
  config.alignment = AlignmentNormal::reference;
  config.terminal_weight = 3.0;
  test::InstanceOptions options;
  options.config = config;
  options.max_normal_tilt = 0.3;
  test::RandomInstance t = test::random_instance(5, options);
  for (int i = 0; i < t.ocp.horizon(); ++i) {
    t.input.n_ref.col(i) = t.ocp.path().interpolated_normal(i, 0.3e-3);
  }
  OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
  const double cost = t.ocp.cost(t.input, t.mu, ws);
  EXPECT_NEAR(bench::independent_cost(t.ocp, t.input, t.mu), cost,
              1e-11 * std::max(1.0, std::abs(cost)));
}

TEST(GapCheck, NonnegativeLeastSquares) {
  // b inside the cone of B's columns: exact, non-negative weights
  Eigen::MatrixXd B(3, 2);
  B << 1, 0, 0, 1, 1, 1;
  Eigen::VectorXd b(3);
  b << 2, 3, 5;
  Eigen::VectorXd z = bench::nonnegative_least_squares(B, b);
  EXPECT_NEAR(z(0), 2.0, 1e-12);
  EXPECT_NEAR(z(1), 3.0, 1e-12);
  // a negative weight is not allowed: the least-squares (2, -1) becomes
  // (z0, 0) with z0 = argmin ||z0 (1, 0, 1) - (2, -1, 1)|| = 1.5
  b << 2, -1, 1;
  z = bench::nonnegative_least_squares(B, b);
  EXPECT_NEAR(z(0), 1.5, 1e-12);
  EXPECT_EQ(z(1), 0.0);
  // no column helps: zero
  b << -1, -1, -2;
  z = bench::nonnegative_least_squares(B, b);
  EXPECT_EQ(z.lpNorm<Eigen::Infinity>(), 0.0);
}

// IPOPT (Gauss-Newton Hessian, tol 1e-12) on seeded random instances
// against the limits: its minimum is certified, and a feasible point 0.05
// rad/s^2 away from it is flagged
TEST(GapCheck, CertifiesAMinimumAndFlagsAPerturbedPoint) {
  int certified = 0, with_active = 0;
  for (unsigned seed = 1; seed <= 9; ++seed) {
    test::RandomInstance t = make_instance(seed);
    const reference::ReferenceResult r = reference::solve_with_ipopt(t.ocp, t.input, t.mu);
    ASSERT_TRUE(r.converged) << "seed " << seed << ": " << r.status;
    const bench::KktCheck c = bench::check_kkt(t.ocp, t.input, r.mu);
    const bench::ThirdSolverResult third = bench::solve_with_ccsaq(t.ocp, t.input, r.mu);
    const double scale = std::max(1.0, std::abs(r.cost));
    std::printf(
        "seed %u: cost %.10f, %d active, stationarity %.1e (abs %.1e), violation %.1e, "
        "complementarity %.1e, reduced eigenvalues [%.3g, %.3g] on %d dimensions, %d stages on "
        "a kink, gradient error %.1e; CCSAQ from it: %.10f (%s)\n",
        seed, r.cost, c.active, c.stationarity, c.stationarity_abs, c.violation, c.complementarity,
        c.min_reduced_eigenvalue, c.max_reduced_eigenvalue, c.reduced_dimension, c.kink_stages,
        c.gradient_error, third.cost, third.status.c_str());
    EXPECT_NEAR(c.independent_cost, c.cost, 1e-11 * scale) << "seed " << seed;
    EXPECT_LE(c.violation, 1e-9) << "seed " << seed;
    // where a stage sits on a clamp of (7) the gradient jumps: no KKT point
    if (c.kink_stages > 0) continue;
    EXPECT_LE(c.gradient_error, 1e-4) << "seed " << seed;
    EXPECT_LE(c.stationarity, 1e-6) << "seed " << seed;
    EXPECT_TRUE(c.second_order()) << "seed " << seed << ": " << c.min_reduced_eigenvalue;
    EXPECT_LE(r.cost - third.cost, 1e-9 * scale) << "seed " << seed << ": CCSAQ moved downhill";
    ++certified;
    with_active += c.active > 0;

    // a feasible point 0.05 rad/s^2 from the minimum in every entry
    Eigen::VectorXd moved = r.mu;
    for (Eigen::Index v = 0; v < moved.size(); ++v) moved(v) += v % 2 == 0 ? 0.05 : -0.05;
    SqpSolver solver(t.ocp, SolverOptions{});
    ASSERT_EQ(solver.project_feasible(t.input, moved), QpStatus::optimal) << "seed " << seed;
    const bench::GapCase g =
        bench::check_gap(t.ocp, t.input, moved, r.mu, "IPOPT", std::abs(r.cost));
    std::printf("  moved: cost %.10f, stationarity %.1e, CCSAQ from it %.10f (%s) -> %s: %s\n",
                g.ours_cost, g.ours.stationarity, g.third_from_ours.cost,
                g.third_from_ours.status.c_str(), bench::to_string(g.verdict), g.why.c_str());
    EXPECT_GT(g.ours_cost, r.cost) << "seed " << seed;
    EXPECT_GE(g.ours.stationarity, 1e-3) << "seed " << seed;
    EXPECT_LT(g.third_from_ours.cost, g.ours_cost - 0.5 * (g.ours_cost - r.cost))
        << "seed " << seed << ": CCSAQ stayed at the moved point";
    EXPECT_EQ(g.verdict, bench::GapVerdict::ours_not_stationary) << "seed " << seed;
  }
  EXPECT_GE(certified, 6);
  EXPECT_GE(with_active, 3);
}

// Instances of the nominal run above the 1e-6 gap (tests/bench/data, written
// by ppfc-bench --only ... --dump): the controller's solution against SLSQP's
// from the same warm start, and the proposed solver change (kink_solve) on
// them. RESULTS.md tells where they come from.
struct NominalCase {
  size_t id;
  bench::GapVerdict verdict;
  double ours_cost, ref_cost;  // the controller's, SLSQP's
  double prototype_cost;       // kink_solve with a segment's end a bound
};

void check_nominal(const std::string& file, const std::vector<NominalCase>& cases) {
  const bench::InstanceSet set = bench::read_dump(std::string(PPFC_SOURCE_DIR) + "/" + file);
  const Ocp& ocp = *set.ocp;
  ASSERT_EQ(set.instances.size(), cases.size()) << file;
  for (size_t i = 0; i < cases.size(); ++i) {
    const NominalCase& expected = cases[i];
    const bench::Instance& inst = set.instances[i];
    ASSERT_EQ(set.recorded_index[i], expected.id) << file;
    OcpInput in = inst.input;
    in.k_hat = inst.k_hat;
    const reference::ReferenceResult ref = reference::solve_with_slsqp(ocp, in, inst.warm_start);
    ASSERT_TRUE(ref.converged) << expected.id << ": " << ref.status;
    const bench::GapCase g =
        bench::check_gap(ocp, in, inst.mu, ref.mu, "SLSQP", std::abs(ref.cost));
    SolverOptions options;
    options.time_limit_s = std::numeric_limits<double>::infinity();
    OcpInput p = inst.input;
    Eigen::VectorXd mu = inst.warm_start;
    int outer = 0, sqp = 0;
    bench::kink_solve(ocp, p, mu, options, true, outer, sqp);
    OcpWorkspace ws(ocp.dof(), ocp.horizon());
    const double prototype = ocp.cost(in, mu, ws);
    std::printf(
        "%s %zu: ours %.8f, SLSQP %.8f, gap %.3g -> %s; CCSAQ from ours %.8f, exact Newton from "
        "ours %.8f; proposed change %.8f (%d outer, %d SQP); %s\n",
        file.c_str(), expected.id, g.ours_cost, g.ref_cost, g.gap, bench::to_string(g.verdict),
        g.third_from_ours.cost, g.newton_from_ours.cost, prototype, outer, sqp, g.why.c_str());
    EXPECT_NEAR(g.ours_cost, expected.ours_cost, 1e-6) << expected.id;
    EXPECT_NEAR(g.ref_cost, expected.ref_cost, 1e-6) << expected.id;
    EXPECT_GT(g.gap, 1e-6) << expected.id;
    EXPECT_EQ(g.verdict, expected.verdict) << expected.id << ": " << g.why;
    EXPECT_NEAR(prototype, expected.prototype_cost, 1e-6) << expected.id;
    EXPECT_NEAR(g.ours.independent_cost, g.ours_cost, 1e-9) << expected.id;
    EXPECT_LE(g.ours.violation, 1e-12) << expected.id;
    EXPECT_LE(g.ref.violation, 1e-12) << expected.id;
    const double gap = g.ours_cost - g.ref_cost;
    if (expected.verdict == bench::GapVerdict::different_local_minimum) {
      // nothing left to gain at ours, and the lower point lies where
      // Algorithm 1 assigns other segments, whose cost is above ours
      EXPECT_LE(g.ours.newton_decrease, 1e-3 * gap) << expected.id;
      EXPECT_LE(g.ours_cost - g.third_from_ours.cost, 1e-2 * gap) << expected.id;
      EXPECT_TRUE(g.ours.second_order()) << expected.id;
      EXPECT_FALSE(g.ref.segments_consistent) << expected.id;
      EXPECT_GT(g.ref.consistent_cost, g.ours.consistent_cost) << expected.id;
    } else {
      // ours on a kink of (7), and the Newton that follows kinks gets within
      // a tenth of the gap of SLSQP
      EXPECT_GE(g.ours.kink_stages, 1) << expected.id;
      EXPECT_GE(g.ours.newton_decrease, 0.5 * gap) << expected.id;
      EXPECT_LE(g.newton_from_ours.cost, g.ref_cost + 0.1 * gap) << expected.id;
    }
  }
}

TEST(GapCheck, NominalRunInstances) {
  check_nominal("tests/bench/data/nominal_gaps.jsonl",
                {{3888, bench::GapVerdict::different_local_minimum, -47994.89898501,
                  -47994.94841179, -47994.89898501},
                 {5207, bench::GapVerdict::ours_not_stationary, -47994.59372180, -47994.64176609,
                  -47994.59372180}});
}

TEST(GapCheck, NominalRunInstancesBeforeTheLoopChange) {
  check_nominal("tests/bench/data/nominal_f5a8460_gaps.jsonl",
                {{3652, bench::GapVerdict::ours_not_stationary, -47357.20383784, -47357.25588665,
                  -47357.25588671},
                 {3845, bench::GapVerdict::ours_not_stationary, -47222.28147608, -47222.33193978,
                  -47222.33193987},
                 {4029, bench::GapVerdict::different_local_minimum, -47823.83968705,
                  -47835.78197202, -47823.83968700}});
}

// the instance file: what --dump writes --load reads back bit for bit, and
// what it cannot replay it refuses by name
TEST(InstanceDump, RoundTripAndRefusals) {
  const std::string data = std::string(PPFC_SOURCE_DIR) + "/tests/bench/data/nominal_gaps.jsonl";
  const bench::InstanceSet set = bench::read_dump(data);
  const std::filesystem::path dir = test::fresh_dir("instance_dump", "round_trip");
  const std::string again = (dir / "again.jsonl").string();
  bench::write_dump(again, set);
  const bench::InstanceSet back = bench::read_dump(again);
  ASSERT_EQ(back.instances.size(), set.instances.size());
  EXPECT_EQ(back.recorded_index, set.recorded_index);
  EXPECT_EQ(back.path_offset, set.path_offset);
  EXPECT_EQ(back.ocp->path().points(), set.ocp->path().points());
  for (size_t i = 0; i < set.instances.size(); ++i) {
    const bench::Instance &a = set.instances[i], &b = back.instances[i];
    EXPECT_EQ(a.input.q0, b.input.q0);
    EXPECT_EQ(a.input.qd0, b.input.qd0);
    EXPECT_EQ(a.input.u0, b.input.u0);
    EXPECT_EQ(a.input.k0, b.input.k0);
    EXPECT_EQ(a.input.n_ref, b.input.n_ref);
    EXPECT_EQ(a.warm_start, b.warm_start);
    EXPECT_EQ(a.mu, b.mu);
    EXPECT_EQ(a.k_hat, b.k_hat);
  }

  // the lines of a file, one edited, written back
  std::ifstream in(data);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  auto refusal = [&](const std::vector<std::string>& edited) {
    const std::string file = (dir / "edited.jsonl").string();
    std::ofstream out(file);
    for (const std::string& line : edited) out << line << "\n";
    out.close();
    try {
      bench::read_dump(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  // version 1: the instance lines alone, without a header
  const std::string v1 = refusal({lines.begin() + 1, lines.end()});
  EXPECT_NE(v1.find("version-1 dump"), std::string::npos) << v1;
  // a recorded cost the OCP does not reproduce (the URDF or (3) changed)
  nlohmann::json line = nlohmann::json::parse(lines[1]);
  line["cost"] = line["cost"].get<double>() + 1e-9;
  std::vector<std::string> edited = lines;
  edited[1] = line.dump();
  const std::string cost = refusal(edited);
  EXPECT_NE(cost.find(":2: the cost at the recorded mu"), std::string::npos) << cost;
  // cut short
  const std::string cut = refusal({lines.begin(), lines.end() - 1});
  EXPECT_NE(cut.find("announces 2 instances, the file holds 1"), std::string::npos) << cut;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ppfc
