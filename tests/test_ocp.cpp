// The OCP (3)-(14): prediction, constraints, and the analytic gradient
// (16)-(21) against central finite differences.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <utility>
#include <vector>

#include "ppfc/ocp.hpp"
#include "random_instances.hpp"
#include "test_support.hpp"

namespace ppfc {
namespace {

// random q within the limits, a curving path near the tool, a random mu
using Instance = test::RandomInstance;
using test::random_instance;

Eigen::VectorXd central_difference(const Ocp& ocp, const OcpInput& in, const Eigen::VectorXd& mu,
                                   double step) {
  OcpWorkspace ws(ocp.dof(), ocp.horizon());  // the numeric side has its own workspace
  Eigen::VectorXd g(mu.size()), x = mu;
  for (int v = 0; v < mu.size(); ++v) {
    const double h = step * std::max(1.0, std::abs(mu(v)));
    x(v) = mu(v) + h;
    const double fp = ocp.cost(in, x, ws);
    x(v) = mu(v) - h;
    const double fm = ocp.cost(in, x, ws);
    x(v) = mu(v);
    g(v) = (fp - fm) / (2 * h);
  }
  return g;
}

TEST(OcpPrediction, MatchesTheRecursionAndTheConstraintMatrix) {
  Instance t = random_instance(3);
  const Ocp& ocp = t.ocp;
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  ocp.predict(t.input, t.mu, ws);
  // (1) step by step
  Eigen::VectorXd q = t.input.q0, qd = t.input.qd0;
  const double dt = ocp.config().dt;
  Eigen::VectorXd lower(ocp.num_constraints()), upper(ocp.num_constraints());
  ocp.constraint_bounds(t.input, lower, upper);
  const Eigen::VectorXd Amu = ocp.constraint_matrix() * t.mu;
  const int n = ocp.dof(), hp = ocp.horizon();
  for (int i = 0; i < hp; ++i) {
    const Eigen::VectorXd u = t.mu.segment(i * n, n);
    q = q + qd * dt + u * dt * dt / 2;
    qd = qd + u * dt;
    EXPECT_TRUE(test::near_relative(ws.q.col(i), q, 0, 1e-14));
    EXPECT_TRUE(test::near_relative(ws.qd.col(i), qd, 0, 1e-14));
    // lower <= A mu <= upper  <=>  q_min <= q_i <= q_max: A mu - lower = q_i - q_min
    EXPECT_TRUE(test::near_relative(Amu.segment(i * n, n) - lower.segment(i * n, n),
                                    q - ocp.model().q_min(), 0, 1e-13));
    EXPECT_TRUE(
        test::near_relative(upper.segment(n * hp + i * n, n) - Amu.segment(n * hp + i * n, n),
                            ocp.model().qd_max() - qd, 0, 1e-13));
  }
}

TEST(OcpGradient, MatchesCentralDifferencesOnRandomInstances) {
  // 120 seeded instances: random q within the limits, curving paths, random mu
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 120; ++seed) {
    Instance t = random_instance(seed);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    Eigen::VectorXd g(t.mu.size());
    const double f = t.ocp.cost_gradient(t.input, t.mu, ws, g);
    EXPECT_NEAR(f, t.ocp.cost(t.input, t.mu, ws), 1e-9 * std::abs(f)) << "seed " << seed;
    const Eigen::VectorXd fd = central_difference(t.ocp, t.input, t.mu, 1e-4);
    const double scale = fd.lpNorm<Eigen::Infinity>();
    worst = std::max(worst, (g - fd).lpNorm<Eigen::Infinity>() / scale);
    // relative error at most 1e-6, entry-wise with a floor of 1e-6 of the largest entry
    ASSERT_TRUE(test::near_relative(g, fd, 1e-6, 1e-6 * scale, "seed " + std::to_string(seed)));
  }
  std::printf("largest gradient error relative to its largest entry: %.3g\n", worst);
}

// PPFC+: the alignment at the reference progress and the terminal weight
OcpConfig plus_config() {
  OcpConfig c;
  c.alignment = AlignmentNormal::reference;
  c.terminal_weight = 5.0;
  c.horizon = 16;
  return c;
}

void set_reference_from_the_start(const Ocp& ocp, OcpInput& in) {
  Kinematics kin(ocp.dof());
  forward_kinematics(ocp.model(), in.q0, kin);
  ocp.set_reference_normals(in, ocp.path().closest_segment(kin.p, 0));
}

TEST(OcpGradient, PlusTermsMatchCentralDifferences) {
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    Instance t = random_instance(seed, plus_config());
    set_reference_from_the_start(t.ocp, t.input);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    Eigen::VectorXd g(t.mu.size());
    const double f = t.ocp.cost_gradient(t.input, t.mu, ws, g);
    EXPECT_NEAR(f, t.ocp.cost(t.input, t.mu, ws), 1e-9 * std::abs(f)) << "seed " << seed;
    const Eigen::VectorXd fd = central_difference(t.ocp, t.input, t.mu, 1e-4);
    const double scale = fd.lpNorm<Eigen::Infinity>();
    worst = std::max(worst, (g - fd).lpNorm<Eigen::Infinity>() / scale);
    ASSERT_TRUE(test::near_relative(g, fd, 1e-6, 1e-6 * scale, "seed " + std::to_string(seed)));
  }
  std::printf("PPFC+ terms: largest gradient error relative to its largest entry: %.3g\n", worst);
}

TEST(OcpPlus, TheTerminalWeightScalesOnlyTheLastStage) {
  // cost(w) - cost(1) = (w - 1) l(x_hp), and l(x_hp) is what a horizon of one
  // stage fewer does not see
  OcpConfig one;
  one.terminal_weight = 1.0;
  OcpConfig five = one;
  five.terminal_weight = 5.0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Instance a = random_instance(seed, one);
    Instance b = random_instance(seed, five);
    OcpWorkspace ws(a.ocp.dof(), a.ocp.horizon());
    const double fa = a.ocp.cost(a.input, a.mu, ws), fb = b.ocp.cost(b.input, b.mu, ws);
    // the same instance with the last stage's state cost alone: weight 0
    OcpConfig zero = one;
    zero.terminal_weight = 0.0;
    Instance c = random_instance(seed, zero);
    const double fc = c.ocp.cost(c.input, c.mu, ws);
    const double last = fa - fc;
    EXPECT_NEAR(fb - fa, 4.0 * last, 1e-9 * std::abs(fa)) << "seed " << seed;
    EXPECT_NE(last, 0.0);
  }
}

TEST(OcpPlus, TheReferenceAlignmentEqualsThePapersWhereTheNormalIsConstant) {
  // with every normal equal, n_dt does not depend on where it is taken: the
  // cost and gradient are the paper's; where the normals turn they differ
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Instance t = random_instance(seed);
    Eigen::Matrix3Xd normals = t.ocp.path().normals();
    for (int c = 0; c < normals.cols(); ++c) normals.col(c) = t.ocp.path().normal(0);
    const Path flat(t.ocp.path().points(), normals);
    OcpConfig reference;
    reference.alignment = AlignmentNormal::reference;
    const Ocp paper(t.ocp.model(), flat, OcpConfig{});
    const Ocp plus(t.ocp.model(), flat, reference);
    OcpInput in = t.input;
    set_reference_from_the_start(plus, in);
    OcpWorkspace ws(paper.dof(), paper.horizon());
    Eigen::VectorXd ga(t.mu.size()), gb(t.mu.size());
    const double fa = paper.cost_gradient(in, t.mu, ws, ga);
    const double fb = plus.cost_gradient(in, t.mu, ws, gb);
    EXPECT_NEAR(fa, fb, 1e-12 * std::abs(fa)) << "seed " << seed;
    EXPECT_TRUE(test::near_relative(ga, gb, 1e-9, 1e-9 * ga.lpNorm<Eigen::Infinity>()));
  }
  Instance t = random_instance(3);  // a curving path: the two differ
  OcpConfig reference;
  reference.alignment = AlignmentNormal::reference;
  const Ocp plus(t.ocp.model(), t.ocp.path(), reference);
  OcpInput in = t.input;
  set_reference_from_the_start(plus, in);
  OcpWorkspace ws(plus.dof(), plus.horizon());
  EXPECT_GT(std::abs(plus.cost(in, t.mu, ws) - t.ocp.cost(in, t.mu, ws)), 1e-6);
}

TEST(OcpGradient, FiniteDifferenceModeAgrees) {
  Instance t = random_instance(42);
  OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
  Eigen::VectorXd g(t.mu.size()), fd(t.mu.size());
  t.ocp.cost_gradient(t.input, t.mu, ws, g);
  t.ocp.cost_gradient_fd(t.input, t.mu, ws, fd);
  EXPECT_TRUE(test::near_relative(g, fd, 1e-3, 1e-3 * g.lpNorm<Eigen::Infinity>()));
}

// a workspace's kinematics serve the next evaluation only at the same joint
// positions of the same OCP: the results are those of a fresh workspace, to
// the bit, whatever was evaluated in it before
TEST(OcpWorkspace, KeptKinematicsGiveAFreshWorkspacesResults) {
  Instance t = random_instance(7);
  const Ocp& a = t.ocp;
  // the same path and gains on another tool frame: another forward kinematics
  const Ocp b(RobotModel::from_urdf_file(test::panda_urdf_path(), "panda_link0", "panda_flange"),
              a.path(), a.config());
  const int nv = a.num_variables();
  const Eigen::VectorXd other = t.mu + Eigen::VectorXd::Constant(nv, 0.5);
  const auto fresh = [&](const Ocp& ocp, const Eigen::VectorXd& mu, Eigen::VectorXd& g,
                         Eigen::MatrixXd& h) {
    OcpWorkspace ws(ocp.dof(), ocp.horizon());
    return ocp.cost_gradient(t.input, mu, ws, g, &h);
  };
  OcpWorkspace shared(a.dof(), a.horizon());
  Eigen::VectorXd g(nv), g_fresh(nv);
  Eigen::MatrixXd h(nv, nv), h_fresh(nv, nv);
  // (ocp, mu) in an order that reuses, changes the point, and changes the OCP
  const std::vector<std::pair<const Ocp*, const Eigen::VectorXd*>> sequence = {
      {&a, &t.mu}, {&a, &t.mu}, {&a, &other}, {&b, &other}, {&a, &other}, {&b, &t.mu}};
  double previous_cost = 0.0;
  for (const auto& [ocp, mu] : sequence) {
    const double cost = ocp->cost(t.input, *mu, shared);
    EXPECT_EQ(cost, ocp->cost_gradient(t.input, *mu, shared, g, &h));
    EXPECT_EQ(cost, fresh(*ocp, *mu, g_fresh, h_fresh));
    EXPECT_TRUE(g == g_fresh);
    EXPECT_TRUE(h == h_fresh);
    previous_cost = cost;
  }
  // the two OCPs differ where they share the point, so a kept kinematics of
  // the other one would have shown above
  EXPECT_NE(previous_cost, a.cost(t.input, t.mu, shared));
}

TEST(OcpHessian, GaussNewtonModelIsSymmetricPositiveDefinite) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Instance t = random_instance(seed);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    Eigen::VectorXd g(t.mu.size());
    Eigen::MatrixXd H(t.mu.size(), t.mu.size());
    t.ocp.cost_gradient(t.input, t.mu, ws, g, &H);
    EXPECT_TRUE(test::near_relative(H, H.transpose(), 0, 0));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
    // at least the 2 k_u I of the input term
    EXPECT_GE(eig.eigenvalues().minCoeff(), 2 * t.ocp.config().gains.k_u * (1 - 1e-9))
        << "seed " << seed;
  }
}

TEST(OcpHessian, ExactWhenTheCostIsQuadratic) {
  // with k_d = k_a = k_v = 0 only the quadratic terms remain, and the model is exact
  OcpConfig config;
  config.gains.k_d = config.gains.k_a = config.gains.k_v = 0.0;
  Instance t = random_instance(9, config);
  OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
  const int nv = t.ocp.num_variables();
  Eigen::VectorXd g(nv), gp(nv), gm(nv), x = t.mu;
  Eigen::MatrixXd H(nv, nv), fd(nv, nv);
  t.ocp.cost_gradient(t.input, t.mu, ws, g, &H);
  for (int v = 0; v < nv; ++v) {
    x(v) += 1e-3;
    t.ocp.cost_gradient(t.input, x, ws, gp);
    x(v) -= 2e-3;
    t.ocp.cost_gradient(t.input, x, ws, gm);
    x(v) += 1e-3;
    fd.col(v) = (gp - gm) / 2e-3;
  }
  EXPECT_TRUE(test::near_relative(H, fd, 1e-8, 1e-10));
}

TEST(OcpStateHessian, ExactWhenTheCostIsQuadratic) {
  // the gradient's derivative by x0 = (q0, qd0): with only the quadratic
  // terms (k_qd's on the velocities, the inputs') the model is exact, so
  // central differences of the gradient in x0 give it
  OcpConfig config;
  config.gains.k_d = config.gains.k_a = config.gains.k_v = 0.0;
  Instance t = random_instance(11, config);
  OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
  const int nv = t.ocp.num_variables(), n = t.ocp.dof();
  Eigen::VectorXd g(nv), gp(nv), gm(nv);
  Eigen::MatrixXd H(nv, nv), M(nv, 2 * n), fd(nv, 2 * n);
  t.ocp.cost_gradient(t.input, t.mu, ws, g, &H, &M);
  for (int c = 0; c < 2 * n; ++c) {
    OcpInput in = t.input;
    double& x = c < n ? in.q0(c) : in.qd0(c - n);
    x += 1e-4;
    t.ocp.cost_gradient(in, t.mu, ws, gp);
    x -= 2e-4;
    t.ocp.cost_gradient(in, t.mu, ws, gm);
    fd.col(c) = (gp - gm) / 2e-4;
  }
  EXPECT_GT(fd.rightCols(n).norm(), 1.0);  // k_qd's share is there to compare
  EXPECT_TRUE(test::near_relative(M, fd, 1e-8, 1e-9));
}

TEST(OcpStateHessian, ItsVelocityColumnsAreTheFirstInputsShiftedOnToThePositions) {
  // by (2), a change dqd0 = v moves every q_i and qd_i as u_1 = v / dt with
  // dq0 = dt v / 2 does; so, the input terms aside, d grad / d qd0 equals
  // H's u_1 columns / dt plus dt / 2 times d grad / d q0 (the same stage
  // blocks through other maps: a check of both chain rules)
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Instance t = random_instance(seed);
    OcpWorkspace ws(t.ocp.dof(), t.ocp.horizon());
    const int nv = t.ocp.num_variables(), n = t.ocp.dof();
    const double dt = t.ocp.config().dt;
    const CostGains& k = t.ocp.config().gains;
    Eigen::VectorXd g(nv);
    Eigen::MatrixXd H(nv, nv), M(nv, 2 * n);
    t.ocp.cost_gradient(t.input, t.mu, ws, g, &H, &M);
    // l_u's share of H's u_1 columns (docs/paper-notes.md: blocks (1,1) and (2,1))
    Eigen::MatrixXd states = H.leftCols(n);
    states.topRows(n).diagonal().array() -= 2.0 * (k.k_u + k.k_du) + 2.0 * k.k_du;
    states.middleRows(n, n).diagonal().array() += 2.0 * k.k_du;
    const Eigen::MatrixXd expected = states / dt + (0.5 * dt) * M.leftCols(n);
    EXPECT_TRUE(test::near_relative(M.rightCols(n), expected, 1e-9, 1e-9)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace ppfc
