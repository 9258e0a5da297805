// ppfc-bench: replays OCP instances recorded from a closed-loop run of the
// controller (by default the testbed's nominal scenario, MuJoCo plant and
// all; --kinematic for the unit tests' kinematic loop along a curved path;
// --load for a file --dump wrote, instance_dump.hpp) and times, on the same
// instances, our solver (Algorithm 2 + SQP), IPOPT, NLopt's SLSQP and our
// solver with finite-difference gradients. Where our cost ends more than
// --gap-threshold above the best reference, both solutions are checked by
// gap_check.hpp (KKT residuals, an independent cost, two more local
// solvers) and the instance is called another local minimum or a stop of
// ours short of one. --trace prints our solver's steps on some instances
// (solver_trace.hpp), --prototype compares the solver change proposed there.
// --modes replaces all of that by the solve modes' comparison (solve_modes.hpp).
//
//   ppfc-bench [--scenario FILE | --kinematic | --load FILE] [--only I,J,...] [--modes]
//              [--dump FILE [--dump-only]] [--json FILE] [--repeat R]
//              [--gap-threshold G] [--trace I,J,...] [--prototype] [--time-limit-ms T]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "gap_check.hpp"
#include "instance_dump.hpp"
#include "kinematic_loop.hpp"
#include "metrics/metric_facts.hpp"
#include "metrics/metrics.hpp"
#include "ppfc/path_following_controller.hpp"
#include "ppfc/sqp_solver.hpp"
#include "reference_solvers.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/mujoco_handles.hpp"
#include "solve_modes.hpp"
#include "solver_trace.hpp"

namespace {

using namespace ppfc;
using nlohmann::json;

using bench::Instance;
using bench::InstanceSet;

// the OCPs the controller solved while printing a testbed scenario, and that
// run's metrics (its wall time per control step by part among them)
InstanceSet record_scenario(const std::string& file, const std::vector<std::string>& sets,
                            app::RunMetrics& metrics) {
  const app::World world = app::build_world(app::load_scenario(file, sets));
  InstanceSet set;
  set.source = file;
  for (const std::string& a : sets) set.source += " --set " + a;
  set.robot = {world.scenario.robot.urdf, world.scenario.robot.base_link,
               world.scenario.robot.tool_link, ""};
  app::RunOptions options;
  options.quiet = true;
  options.on_print_step = [&](const Controller& any, const ControlOutput& r) {
    const auto* ppfc = dynamic_cast<const PathFollowingController*>(&any);
    if (!ppfc || r.status != StepStatus::ok) return;
    const PathFollowingController& controller = *ppfc;
    if (!set.ocp) set.ocp = std::make_unique<Ocp>(controller.ocp());
    set.instances.push_back({controller.last_input(), controller.warm_start(),
                             controller.solution(), controller.last_input().k_hat});
  };
  const app::RunResult run = app::run_world(world, options);
  std::fprintf(stderr, "%s: %s, %zu instances\n", file.c_str(),
               app::outcome_text(run.metrics.outcome), set.instances.size());
  if (!set.ocp) throw std::runtime_error(file + ": the run solved no OCP");
  metrics = run.metrics;
  return set;
}

// the same OCP with the robot's joint velocity limits times scale
std::unique_ptr<Ocp> with_velocity_scale(const Ocp& ocp, const bench::RobotSource& robot,
                                         double scale) {
  LimitOverrides limits;
  limits.q_min = ocp.model().q_min();
  limits.q_max = ocp.model().q_max();
  limits.qd_max = scale * ocp.model().qd_max();
  RobotModel model =
      RobotModel::from_urdf_file(robot.urdf, robot.base_link, robot.tool_link, limits);
  return std::make_unique<Ocp>(std::move(model), ocp.path(), ocp.config());
}

InstanceSet record_closed_loop() {
  // a closed loop along a curved path through a 2 mm calibration error
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  PathFollowingController controller(c.model, c.path, {},
                                     std::make_unique<LayerHeightController>());
  InstanceSet set;
  set.source = "kinematic";
  set.robot = {test::panda_urdf_path(), "panda_link0", "panda_tool", ""};
  test::run_kinematic_loop(controller, c, 5000, [&](const test::LoopSample& s) {
    if (s.step.status != StepStatus::ok) return;
    set.instances.push_back({controller.last_input(), controller.warm_start(),
                             controller.solution(), controller.last_input().k_hat});
  });
  set.ocp = std::make_unique<Ocp>(c.model, c.path, OcpConfig{});
  return set;
}

struct Timing {
  std::vector<double> us;
  double percentile(double p) const {
    std::vector<double> s = us;
    std::sort(s.begin(), s.end());
    const double pos = p * (s.size() - 1);
    const size_t lo = static_cast<size_t>(pos);
    const size_t hi = std::min(lo + 1, s.size() - 1);
    return s[lo] + (pos - lo) * (s[hi] - s[lo]);
  }
  json summary() const {
    return {{"median_us", percentile(0.5)},
            {"p90_us", percentile(0.9)},
            {"p99_us", percentile(0.99)},
            {"max_us", percentile(1.0)}};
  }
};

// iterations of one solve, to see where the time of the slow ones goes
struct Effort {
  int outer = 0, sqp = 0, qp = 0;
  SolveStatus status = SolveStatus::converged;
};

// what our first pass gave on each instance: the cost with the recorded
// k_hat (the problem the references solve), the solution, the segment
// sequence of the last inner problem
struct OursResult {
  std::vector<double> cost;
  std::vector<Eigen::VectorXd> mu;
  std::vector<Eigen::VectorXi> k_hat;
};

// Algorithm 2 on every instance in recorded order (so the QP's warm start
// sees the sequence the controller saw); the fastest of `repeat` passes
Timing time_ours(const Ocp& ocp, const std::vector<Instance>& instances, SolverOptions options,
                 GradientMode mode, int repeat, OursResult* result,
                 std::vector<Effort>* effort = nullptr) {
  options.gradient = mode;
  SqpSolver solver(ocp, options);
  Timing t;
  t.us.assign(instances.size(), 1e300);
  if (result) *result = {std::vector<double>(instances.size(), 0.0), {}, {}};
  Eigen::VectorXd mu(ocp.num_variables());
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  for (int r = 0; r < repeat; ++r) {
    solver.clear_warm_start();
    for (size_t i = 0; i < instances.size(); ++i) {
      mu = instances[i].warm_start;
      const SolveStats& st = solver.solve(instances[i].input, mu);
      t.us[i] = std::min(t.us[i], 1e6 * st.solve_time_s);
      if (effort && r == 0) {
        effort->resize(instances.size());
        (*effort)[i] = {st.outer_iterations, st.sqp_iterations, st.qp_iterations, st.status};
      }
      if (result && r == 0) {
        result->mu.push_back(mu);
        result->k_hat.push_back(solver.problem().k_hat);
        OcpInput in = instances[i].input;
        in.k_hat = instances[i].k_hat;
        result->cost[i] = ocp.cost(in, mu, ws);
      }
    }
  }
  return t;
}

struct ReferenceRun {
  std::vector<double> cost;  // 1e300 where the solver did not converge
  std::vector<Eigen::VectorXd> mu;
  int failures = 0;
};

template <typename Solve>
Timing time_reference(const std::vector<Instance>& instances, Solve solve, ReferenceRun& run) {
  Timing t;
  run = {};
  for (const Instance& inst : instances) {
    OcpInput in = inst.input;
    in.k_hat = inst.k_hat;
    reference::ReferenceResult r = solve(in, inst.warm_start);
    t.us.push_back(1e6 * r.time_s);
    run.cost.push_back(r.converged ? r.cost : 1e300);
    run.mu.push_back(std::move(r.mu));
    if (!r.converged) ++run.failures;
  }
  return t;
}

// the gap section: every instance above the threshold, both solutions
// checked; positions receives each one's place in instances (GapCase::instance
// is its number in the whole set, ids)
// where our solve ended on another K_hat than the recorded one, the
// references solved another problem than ours: both again on ours
struct OwnSegments {
  bool differs = false;
  double ours = 0.0, ipopt = 0.0, slsqp = 0.0, gap = 0.0;
};

std::vector<bench::GapCase> check_gaps(const Ocp& ocp, const std::vector<Instance>& instances,
                                       const std::vector<size_t>& ids, const OursResult& ours,
                                       const ReferenceRun& ipopt, const ReferenceRun& slsqp,
                                       double threshold, std::vector<size_t>& positions,
                                       std::vector<OwnSegments>& own) {
  std::vector<bench::GapCase> out;
  positions.clear();
  own.clear();
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  for (size_t i = 0; i < instances.size(); ++i) {
    const bool ipopt_best = ipopt.cost[i] <= slsqp.cost[i];
    const double ref = std::min(ipopt.cost[i], slsqp.cost[i]);
    const double best = std::min(ours.cost[i], ref);
    const double scale = std::max(std::abs(best), 1e-12);
    if ((ours.cost[i] - best) / scale <= threshold) continue;
    OcpInput in = instances[i].input;
    in.k_hat = instances[i].k_hat;
    bench::GapCase g = bench::check_gap(ocp, in, ours.mu[i], ipopt_best ? ipopt.mu[i] : slsqp.mu[i],
                                        ipopt_best ? "IPOPT" : "SLSQP", scale);
    g.instance = ids[i];
    OwnSegments o;
    if (ours.k_hat[i] != instances[i].k_hat) {
      // the references again, on the K_hat our solve ended on, and the
      // check there when the gap stays
      o.differs = true;
      in.k_hat = ours.k_hat[i];
      o.ours = ocp.cost(in, ours.mu[i], ws);
      const reference::ReferenceResult a =
          reference::solve_with_ipopt(ocp, in, instances[i].warm_start);
      const reference::ReferenceResult b =
          reference::solve_with_slsqp(ocp, in, instances[i].warm_start);
      o.ipopt = a.converged ? a.cost : 1e300;
      o.slsqp = b.converged ? b.cost : 1e300;
      const double own_best = std::min({o.ours, o.ipopt, o.slsqp});
      const double own_scale = std::max(std::abs(own_best), 1e-12);
      o.gap = (o.ours - own_best) / own_scale;
      if (o.gap > threshold) {
        const bool a_best = o.ipopt <= o.slsqp;
        g = bench::check_gap(ocp, in, ours.mu[i], a_best ? a.mu : b.mu, a_best ? "IPOPT" : "SLSQP",
                             own_scale);
        g.instance = ids[i];
      }
    }
    out.push_back(std::move(g));
    positions.push_back(i);
    own.push_back(o);
  }
  return out;
}

void print_gaps(const std::vector<bench::GapCase>& gaps, const std::vector<size_t>& positions,
                const std::vector<OwnSegments>& own, const OursResult& ours,
                const std::vector<Instance>& instances, const std::vector<Effort>& effort,
                double threshold) {
  int counts[3] = {0, 0, 0}, own_closed = 0;
  for (size_t c = 0; c < gaps.size(); ++c) {
    if (own[c].differs && own[c].gap <= threshold) {
      ++own_closed;
    } else {
      ++counts[static_cast<int>(gaps[c].verdict)];
    }
  }
  std::printf(
      "cost gap check: %zu instances above %.0e (ours vs the best of IPOPT and SLSQP): %d "
      "different local minima, %d ours not stationary (fixable), %d reference not a local "
      "minimum, %d within %.0e on the K_hat our solve ended on\n",
      gaps.size(), threshold, counts[0], counts[1], counts[2], own_closed, threshold);
  if (gaps.empty()) return;
  std::printf(
      "  %5s %-20s %8s | %15s %15s | %15s %15s | %15s %15s | %7s %7s | %7s %7s | %5s %5s | %4s "
      "%7s %3s %3s | %s\n",
      "inst", "ours status", "gap", "ours", "ref", "CCSAQ<-ours", "CCSAQ<-ref", "Newton<-ours",
      "Newton<-ref", "stat", "stat_r", "gain", "gain_r", "eig", "eig_r", "kink", "max|du|", "act",
      "seg", "verdict");
  for (size_t c = 0; c < gaps.size(); ++c) {
    const bench::GapCase& g = gaps[c];
    const size_t at = positions[c];
    const Effort& e = effort[at];
    char status[40], kinks[16];
    std::snprintf(status, sizeof status, "%s %d/%d", to_string(e.status), e.outer, e.sqp);
    std::snprintf(kinks, sizeof kinks, "%d/%d", g.ours.kink_stages, g.ref.kink_stages);
    std::printf(
        "  %5zu %-20s %8.2e | %15.8f %15.8f | %15.8f %15.8f | %15.8f %15.8f | %7.0e %7.0e | %7.0e "
        "%7.0e | %5.2f %5.2f | %4s %7.3f %3d %3d | %s%s%s\n",
        g.instance, status, g.gap, g.ours_cost, g.ref_cost, g.third_from_ours.cost,
        g.third_from_ref.cost, g.newton_from_ours.cost, g.newton_from_ref.cost,
        g.ours.stationarity_abs, g.ref.stationarity_abs, g.ours.newton_decrease,
        g.ref.newton_decrease, g.ours.min_reduced_eigenvalue, g.ref.min_reduced_eigenvalue, kinks,
        g.max_du, g.active_differ, g.segments_differ,
        own[c].differs && own[c].gap <= threshold ? "no gap on the K_hat ours ended on"
                                                  : to_string(g.verdict),
        g.reference == "SLSQP" ? " (vs SLSQP)" : "",
        ours.k_hat[at] == instances[at].k_hat ? "" : " [ours on another K_hat]");
  }
  std::printf(
      "  (status: outer/SQP iterations; ref: the lower of IPOPT and SLSQP; CCSAQ, Newton: the "
      "cost where NLopt's CCSAQ and an exact-Hessian Newton that follows kinks of (7) end from "
      "each point; stat: ||grad - A_act^T y||_inf with NNLS multipliers y; gain: what one step "
      "of that Newton would still gain there, in cost units; eig: smallest reduced-Hessian "
      "eigenvalue; kink: stages on a kink of (7), ours/ref; max|du|: rad/s^2; act: rows active "
      "at one point only; seg: stages where Algorithm 1 picks other segments at the two points)\n");
  double worst_violation = 0, worst_compl = 0, worst_cost_diff = 0, worst_grad = 0;
  double worst_rel_stat = 0, worst_sign = 0;
  int kinks = 0, inconsistent_ours = 0, inconsistent_ref = 0, ref_higher_consistent = 0;
  for (const bench::GapCase& g : gaps) {
    for (const bench::KktCheck* c : {&g.ours, &g.ref}) {
      worst_violation = std::max(worst_violation, c->violation);
      worst_compl = std::max(worst_compl, c->complementarity);
      worst_cost_diff = std::max(worst_cost_diff, std::abs(c->cost - c->independent_cost) /
                                                      std::max(1.0, std::abs(c->cost)));
      worst_grad = std::max(worst_grad, c->gradient_error);
      worst_rel_stat = std::max(worst_rel_stat, c->stationarity);
      worst_sign = std::max(worst_sign, c->sign_residual);
      kinks += c->kink_stages > 0;
    }
    inconsistent_ours += !g.ours.segments_consistent;
    inconsistent_ref += !g.ref.segments_consistent;
    ref_higher_consistent +=
        !g.ref.segments_consistent && g.ref.consistent_cost >= g.ours.consistent_cost;
  }
  std::printf(
      "  at all %zu x 2 points: max violation %.1e, complementarity %.1e, wrong-sign residual "
      "%.1e, stationarity relative to max(1, ||grad||_inf) up to %.2g; independent cost within "
      "%.1e "
      "relative, analytic gradient within %.1e of central differences; %d points with a stage "
      "within 1e-7 m of a kink of (7)\n",
      gaps.size(), worst_violation, worst_compl, worst_sign, worst_rel_stat, worst_cost_diff,
      worst_grad, kinks);
  std::printf(
      "  Algorithm 1 picks another K_hat at %d of ours and %d of the references' points; at %d of "
      "those references' points the cost with that K_hat is not below ours\n",
      inconsistent_ours, inconsistent_ref, ref_higher_consistent);
  for (size_t c = 0; c < gaps.size(); ++c) {
    if (own[c].differs && own[c].gap <= threshold) continue;  // below
    std::printf("  %zu: %s: %s\n", gaps[c].instance, to_string(gaps[c].verdict),
                gaps[c].why.c_str());
  }
  auto cost_text = [](double c) {
    char text[32];
    std::snprintf(text, sizeof text, c >= 1e299 ? "failed" : "%.8f", c);
    return std::string(text);
  };
  for (size_t c = 0; c < gaps.size(); ++c) {
    if (!own[c].differs) continue;
    std::printf(
        "  %zu: our solve ended on another K_hat than the recorded one; on ours: ours %s, IPOPT "
        "%s, SLSQP %s, gap %.3g%s\n",
        gaps[c].instance, cost_text(own[c].ours).c_str(), cost_text(own[c].ipopt).c_str(),
        cost_text(own[c].slsqp).c_str(), own[c].gap,
        own[c].gap > threshold ? " (the row above and its check are on ours)" : "");
  }
}

json kkt_json(const bench::KktCheck& c) {
  return {{"cost", c.cost},
          {"independent_cost", c.independent_cost},
          {"gradient_norm", c.gradient_norm},
          {"gradient_error", c.gradient_error},
          {"active", c.active},
          {"stationarity", c.stationarity},
          {"stationarity_abs", c.stationarity_abs},
          {"sign_residual", c.sign_residual},
          {"newton_decrease", c.newton_decrease},
          {"consistent_cost", c.consistent_cost},
          {"multiplier_norm", c.multiplier_norm},
          {"violation", c.violation},
          {"complementarity", c.complementarity},
          {"min_reduced_eigenvalue", c.min_reduced_eigenvalue},
          {"max_reduced_eigenvalue", c.max_reduced_eigenvalue},
          {"reduced_dimension", c.reduced_dimension},
          {"kink_distance_m", c.kink_distance},
          {"kink_stages", c.kink_stages},
          {"segments_consistent", c.segments_consistent}};
}

json gaps_json(const std::vector<bench::GapCase>& gaps, const std::vector<size_t>& positions,
               const std::vector<OwnSegments>& own, const std::vector<Effort>& effort) {
  json out = json::array();
  for (size_t c = 0; c < gaps.size(); ++c) {
    const bench::GapCase& g = gaps[c];
    const Effort& e = effort[positions[c]];
    auto third = [](const bench::ThirdSolverResult& t) {
      return json{{"cost", t.cost},
                  {"status", t.status},
                  {"evaluations", t.evaluations},
                  {"moved", t.moved},
                  {"violation", t.violation}};
    };
    out.push_back({{"instance", g.instance},
                   {"ours_status", to_string(e.status)},
                   {"ours_outer", e.outer},
                   {"ours_sqp", e.sqp},
                   {"reference", g.reference},
                   {"gap", g.gap},
                   {"ours_cost", g.ours_cost},
                   {"ref_cost", g.ref_cost},
                   {"ours", kkt_json(g.ours)},
                   {"ref", kkt_json(g.ref)},
                   {"ccsaq_from_ours", third(g.third_from_ours)},
                   {"ccsaq_from_ref", third(g.third_from_ref)},
                   {"exact_newton_from_ours", third(g.newton_from_ours)},
                   {"exact_newton_from_ref", third(g.newton_from_ref)},
                   {"max_du", g.max_du},
                   {"active_differ", g.active_differ},
                   {"segments_differ", g.segments_differ},
                   {"max_dlambda_m", g.max_dlambda},
                   {"ours_local_minimum", g.ours_local_minimum},
                   {"ref_local_minimum", g.ref_local_minimum},
                   {"verdict", to_string(g.verdict)},
                   {"ours_on_another_k_hat", own[c].differs},
                   {"on_ours_k_hat",
                    {{"ours", own[c].ours},
                     {"ipopt", own[c].ipopt},
                     {"slsqp", own[c].slsqp},
                     {"gap", own[c].gap}}},
                   {"why", g.why}});
  }
  return out;
}

// the proposed change (kink_solve) on every instance, with a kink at a
// segment's end crossed like any other (end_as_bound false) or a bound: its
// cost with the recorded K_hat against ours and the best reference's
json compare_prototype(const Ocp& ocp, const std::vector<Instance>& instances,
                       const std::vector<size_t>& ids, const SolverOptions& options,
                       const OursResult& ours, const std::vector<Effort>& effort,
                       const ReferenceRun& ipopt, const ReferenceRun& slsqp, double threshold,
                       bool end_as_bound) {
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  int lower = 0, higher = 0, above = 0, same_k_hat = 0, capped = 0, ours_capped = 0;
  // the same with each point's own K_hat from Algorithm 1 (Algorithm 2's objective)
  int lower_c = 0, higher_c = 0;
  double max_gain_c = 0.0, max_loss_c = 0.0;
  std::string higher_c_ids;
  double max_gain = 0.0, max_loss = 0.0, max_gap = 0.0, outer_sum = 0.0, sqp_sum = 0.0;
  size_t worst = 0;
  std::string higher_ids;
  for (size_t i = 0; i < instances.size(); ++i) {
    OcpInput in = instances[i].input;
    Eigen::VectorXd mu = instances[i].warm_start;
    int outer = 0, sqp = 0;
    bench::kink_solve(ocp, in, mu, options, end_as_bound, outer, sqp);
    outer_sum += outer;
    sqp_sum += sqp;
    capped += outer == options.max_outer_iterations;
    ours_capped += effort[i].outer == options.max_outer_iterations;
    same_k_hat += in.k_hat == instances[i].k_hat;
    OcpInput own = instances[i].input;
    ocp.update_segments(own, mu, ws);
    const double consistent = ocp.cost(own, mu, ws);
    ocp.update_segments(own, ours.mu[i], ws);
    const double ours_consistent = ocp.cost(own, ours.mu[i], ws);
    in.k_hat = instances[i].k_hat;
    const double cost = ocp.cost(in, mu, ws);
    const double best = std::min({cost, ipopt.cost[i], slsqp.cost[i]});
    const double scale = std::max(std::abs(best), 1e-12);
    const double change = (cost - ours.cost[i]) / scale;
    lower += change < -threshold;
    if (change > threshold) {
      ++higher;
      if (higher <= 10) higher_ids += (higher > 1 ? " " : "") + std::to_string(ids[i]);
    }
    max_gain = std::max(max_gain, -change);
    max_loss = std::max(max_loss, change);
    const double change_c = (consistent - ours_consistent) / scale;
    lower_c += change_c < -threshold;
    if (change_c > threshold) {
      ++higher_c;
      if (higher_c <= 10) higher_c_ids += (higher_c > 1 ? " " : "") + std::to_string(ids[i]);
    }
    max_gain_c = std::max(max_gain_c, -change_c);
    max_loss_c = std::max(max_loss_c, change_c);
    const double gap = (cost - best) / scale;
    above += gap > threshold;
    if (gap > max_gap) {
      max_gap = gap;
      worst = i;
    }
  }
  const double n = static_cast<double>(std::max<size_t>(instances.size(), 1));
  std::printf(
      "proposed change (kink rows in the QP, a segment's end %s; prototype, not timed): %d "
      "instances more than %.0e below ours, %d above (%s; largest %.3g below, %.3g above); "
      "largest gap to the best reference %.3g (instance %zu), %d above %.0e; %d of %zu end on the "
      "recorded K_hat, %d at the cap of outer iterations (ours: %d); %.2f outer, %.1f SQP "
      "iterations per solve\n",
      end_as_bound ? "a bound" : "crossed", lower, threshold, higher, higher_ids.c_str(), max_gain,
      max_loss, max_gap, ids[worst], above, threshold, same_k_hat, instances.size(), capped,
      ours_capped, outer_sum / n, sqp_sum / n);
  std::printf(
      "  with each point's own K_hat (Algorithm 1 at it): %d more than %.0e below ours, %d above "
      "(%s; largest %.3g below, %.3g above)\n",
      lower_c, threshold, higher_c, higher_c_ids.c_str(), max_gain_c, max_loss_c);
  return {{"end_as_bound", end_as_bound},
          {"consistent_below_ours", lower_c},
          {"consistent_above_ours", higher_c},
          {"consistent_max_gain", max_gain_c},
          {"consistent_max_loss", max_loss_c},
          {"below_ours", lower},
          {"above_ours", higher},
          {"max_gain", max_gain},
          {"max_loss", max_loss},
          {"max_rel_cost_gap", max_gap},
          {"above_gap_threshold", above},
          {"same_k_hat", same_k_hat},
          {"outer_cap", capped},
          {"mean_outer", outer_sum / n},
          {"mean_sqp", sqp_sum / n}};
}

// where the time goes: iterations of the slowest 1 % against the rest
void print_effort(const Timing& ours, const std::vector<Effort>& effort,
                  const std::vector<size_t>& ids) {
  const double p99 = ours.percentile(0.99);
  auto effort_line = [&](const char* name, bool slow) {
    double n = 0, outer = 0, sqp = 0, qp = 0, us = 0;
    for (size_t i = 0; i < ours.us.size(); ++i) {
      if ((ours.us[i] >= p99) != slow) continue;
      ++n;
      outer += effort[i].outer;
      sqp += effort[i].sqp;
      qp += effort[i].qp;
      us += ours.us[i];
    }
    if (n == 0) return;
    std::printf(
        "%-28s %4.0f solves: %5.2f outer, %5.1f SQP iterations, %6.1f QP active-set steps, %6.1f "
        "us per SQP iteration\n",
        name, n, outer / n, sqp / n, qp / n, us / std::max(sqp, 1.0));
  };
  effort_line("ours, slowest 1 %", true);
  for (size_t i = 0; i < ours.us.size(); ++i) {
    if (ours.us[i] >= p99) {
      std::printf("  instance %zu: %.0f us, %s after %d outer, %d SQP iterations\n", ids[i],
                  ours.us[i], to_string(effort[i].status), effort[i].outer, effort[i].sqp);
    }
  }
  effort_line("ours, the other 99 %", false);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ppfc-bench: solve times of the PPFC's OCP against IPOPT and SLSQP"};
  std::string json_file, dump_file, load_file;
  bool dump_only = false, prototype = false, no_references = false, modes = false;
  std::vector<std::string> sets;
  std::vector<size_t> trace, only;
  int repeat = 3;
  double gap_threshold = 1e-6;
  app.add_option("--json", json_file, "write the summary as JSON");
  std::string solves_file;
  double velocity_scale = 1.0;
  app.add_option("--velocity-limit-scale", velocity_scale,
                 "solve the instances with the robot's joint velocity limits times this (< 1: "
                 "QPs with active rows, for the bounded QP's work)")
      ->check(CLI::PositiveNumber);
  app.add_option("--solves", solves_file,
                 "--modes: write every solve of every pass as CSV (mode, pass, instance, times, "
                 "preempted, status, iterations)");
  app.add_option("--dump", dump_file, "write the instances, one JSON object per line");
  app.add_flag("--dump-only", dump_only, "stop after writing --dump, solve nothing");
  app.add_flag("--prototype", prototype,
               "also solve every instance with the proposed solver change (kink rows in the QP, "
               "solver_trace.hpp) and compare its costs with ours and the references'");
  app.add_option("--trace", trace,
                 "print what our solver does on these instances, step by step, and stop")
      ->delimiter(',');
  app.add_option("--only", only,
                 "run the benchmark on these instances only (in this order; the numbers in the "
                 "output stay those of the whole set)")
      ->delimiter(',');
  app.add_option("--repeat", repeat, "passes over the instances for our solver (fastest kept)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--modes", modes,
               "solve the instances in each controller.solve_mode (converged, rti, deadline), "
               "alternating pass by pass, and compare their times and costs (nothing else)");
  app.add_flag("--no-references", no_references,
               "solve with ours only (both gradients): no IPOPT, SLSQP or gap check, for "
               "horizons where IPOPT takes hours");
  app.add_option("--gap-threshold", gap_threshold,
                 "check both solutions of every instance whose relative cost gap is above this")
      ->capture_default_str();
  SolverOptions options;  // the controller's defaults unless changed here
  // scenarios/nominal.yaml's enforce_time_limit: false, so that a solve
  // ends where the controller's did, whatever the machine's load
  options.time_limit_s = std::numeric_limits<double>::infinity();
  double time_limit_ms = 0.0;
  app.add_option("--step-tolerance", options.step_tolerance, "SQP step tolerance, rad/s^2")
      ->capture_default_str();
  app.add_option("--decrease-tolerance", options.decrease_tolerance,
                 "SQP predicted-decrease tolerance, relative to 1 + |J|")
      ->capture_default_str();
  app.add_option("--max-sqp-iterations", options.max_sqp_iterations, "SQP iterations per solve")
      ->capture_default_str();
  app.add_option("--time-limit-ms", time_limit_ms,
                 "wall-clock cap on one solve, ms (0: none, as the nominal scenario's "
                 "controller, enforce_time_limit: false)")
      ->capture_default_str();
  bool segments_as_listed = false;
  app.add_flag("--segments-as-listed", segments_as_listed,
               "Algorithm 2 as the paper lists it: each inner problem solved to the end before "
               "the segments are updated (SolverOptions::segments_each_step = false)");
  double deadline_us = options.deadline_s * 1e6;
  app.add_option("--deadline-us", deadline_us, "--modes: the deadline mode's deadline, us")
      ->capture_default_str();
  app.add_option("--realtime-qp-iterations", options.realtime_qp_iterations,
                 "--modes: the bound on a QP's iterations in rti and deadline")
      ->capture_default_str();
  app.add_option("--stall-tolerance", options.stall_tolerance,
                 "a backtracked SQP step decreasing J by less than this, relative to 1 + |J|, "
                 "ends the SQP")
      ->capture_default_str();
  std::string scenario = std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml";
  bool kinematic = false;
  auto* scenario_option =
      app.add_option("--scenario", scenario, "record the instances from this testbed run")
          ->capture_default_str();
  auto* kinematic_flag =
      app.add_flag("--kinematic", kinematic,
                   "record them from the kinematic loop of the unit tests instead (a curved path)");
  auto* set_option =
      app.add_option("--set", sets,
                     "override a key of the recorded scenario: key.path=value, as ppfc-sim run "
                     "(controller.horizon=16)")
          ->excludes(kinematic_flag);
  app.add_option("--load", load_file, "read them from a file of --dump instead of recording them")
      ->excludes(scenario_option)
      ->excludes(kinematic_flag)
      ->excludes(set_option);
  CLI11_PARSE(app, argc, argv);
  options.segments_each_step = !segments_as_listed;
  options.deadline_s = 1e-6 * deadline_us;
  if (time_limit_ms > 0.0) options.time_limit_s = 1e-3 * time_limit_ms;

  try {
    app::install_mujoco_error_handler();
    InstanceSet set;
    std::optional<app::RunMetrics> recording;  // the testbed run the instances come from
    if (!load_file.empty()) {
      set = bench::read_dump(load_file);
      std::fprintf(stderr, "%s: %zu instances recorded from %s\n", load_file.c_str(),
                   set.instances.size(), set.source.c_str());
    } else if (kinematic) {
      set = record_closed_loop();
    } else {
      set = record_scenario(scenario, sets, recording.emplace());
    }
    if (velocity_scale != 1.0) set.ocp = with_velocity_scale(*set.ocp, set.robot, velocity_scale);
    // ids: each instance's number in the recorded run
    std::vector<size_t> ids = set.recorded_index;
    if (ids.empty()) {
      ids.resize(set.instances.size());
      for (size_t i = 0; i < ids.size(); ++i) ids[i] = i;
    }
    auto position_of = [&](size_t id, const char* option) {
      const auto it = std::find(ids.begin(), ids.end(), id);
      if (it == ids.end()) {
        throw std::runtime_error(std::string(option) + ": no instance " + std::to_string(id));
      }
      return static_cast<size_t>(it - ids.begin());
    };
    if (!only.empty()) {
      std::vector<Instance> subset;
      for (size_t id : only) subset.push_back(set.instances[position_of(id, "--only")]);
      set.instances = std::move(subset);
      ids = only;
      set.recorded_index = ids;
    }
    if (!dump_file.empty()) {
      // a subset only on the part of the path it uses
      if (only.empty()) {
        bench::write_dump(dump_file, set);
      } else {
        bench::write_dump(dump_file, bench::trimmed(set));
      }
      std::fprintf(stderr, "wrote %zu instances to %s\n", set.instances.size(), dump_file.c_str());
    }
    if (dump_only) return 0;
    if (!trace.empty()) {
      for (size_t id : trace) {
        const Instance& inst = set.instances[position_of(id, "--trace")];
        bench::trace_solve(stdout, *set.ocp, inst.input, inst.warm_start, inst.k_hat, options, id);
      }
      return 0;
    }
    const Ocp& ocp = *set.ocp;
    const std::vector<Instance>& instances = set.instances;
    std::fprintf(stderr, "recorded %zu instances (h_p = %d, n = %d)\n", instances.size(),
                 ocp.horizon(), ocp.dof());

    if (modes) {
      const std::vector<bench::ModeRun> runs = bench::run_modes(ocp, instances, options, repeat);
      std::printf("%zu instances from %s, h_p = %d, n = %d, one core\n", instances.size(),
                  set.source.c_str(), ocp.horizon(), ocp.dof());
      bench::print_modes(runs, options.deadline_s, repeat);
      if (!solves_file.empty()) bench::write_solves_csv(solves_file, runs, ids);
      if (!json_file.empty()) {
        std::ofstream(json_file) << bench::modes_json(runs, options.deadline_s, repeat).dump(2)
                                 << "\n";
      }
      return 0;
    }
    OursResult ours_result;
    ReferenceRun ipopt_run, slsqp_run;
    std::vector<Effort> effort;
    const Timing ours =
        time_ours(ocp, instances, options, GradientMode::analytic, repeat, &ours_result, &effort);
    const Timing fd =
        time_ours(ocp, instances, options, GradientMode::finite_difference, repeat, nullptr);
    std::printf("%zu instances, h_p = %d, n = %d, one core\n", instances.size(), ocp.horizon(),
                ocp.dof());
    // the closed loop they came from, timed as ppfc-sim run times it (copying
    // each instance out counts as the controllers' work; no trace file is written)
    if (recording) {
      std::printf("the recording run (%s): %.1fx real time, %s\n", set.source.c_str(),
                  recording->realtime_factor, app::step_timing_text(*recording).c_str());
    }
    std::printf("%-28s %10s %10s %10s %10s\n", "solver", "median us", "p90 us", "p99 us", "max us");
    auto row = [](const char* name, const Timing& t) {
      std::printf("%-28s %10.1f %10.1f %10.1f %10.1f\n", name, t.percentile(0.5), t.percentile(0.9),
                  t.percentile(0.99), t.percentile(1.0));
    };
    row("ours (analytic gradient)", ours);
    row("ours (finite differences)", fd);
    auto gradient_line = [&]() {
      std::printf("analytic vs finite-difference gradient: median %.0f %% less time\n",
                  100.0 * (1.0 - ours.percentile(0.5) / fd.percentile(0.5)));
    };
    json summary = {{"instances", instances.size()},
                    {"horizon", ocp.horizon()},
                    {"dof", ocp.dof()},
                    {"ours", ours.summary()},
                    {"fd_gradient", fd.summary()}};
    if (recording) {
      // the metrics that depend on the machine, as trials.csv's comparisons set them apart
      const json metrics = app::to_json(*recording);
      json run = {{"source", set.source}};
      for (const auto& [key, value] : metrics.items()) {
        if (app::depends_on_machine(key)) run[key] = value;
      }
      summary["recording_run"] = run;
    }
    if (no_references) {
      gradient_line();
      print_effort(ours, effort, ids);
      if (!json_file.empty()) {
        summary["references"] = false;
        std::ofstream(json_file) << summary.dump(2) << "\n";
      }
      return 0;
    }
    const Timing ipopt = time_reference(
        instances,
        [&](const OcpInput& in, const Eigen::VectorXd& mu0) {
          return reference::solve_with_ipopt(ocp, in, mu0);
        },
        ipopt_run);
    const Timing slsqp = time_reference(
        instances,
        [&](const OcpInput& in, const Eigen::VectorXd& mu0) {
          return reference::solve_with_slsqp(ocp, in, mu0);
        },
        slsqp_run);
    const std::vector<double>& ours_cost = ours_result.cost;
    const std::vector<double>& ipopt_cost = ipopt_run.cost;
    const std::vector<double>& slsqp_cost = slsqp_run.cost;

    // how far our cost is above the best of the three
    double max_gap = 0.0;
    size_t worst = 0;
    int above_target = 0;  // instances with a gap above the threshold
    for (size_t i = 0; i < instances.size(); ++i) {
      const double best = std::min({ours_cost[i], ipopt_cost[i], slsqp_cost[i]});
      const double gap = (ours_cost[i] - best) / std::max(std::abs(best), 1e-12);
      if (gap > gap_threshold) ++above_target;
      if (gap > max_gap) {
        max_gap = gap;
        worst = i;
      }
    }

    row("IPOPT (L-BFGS)", ipopt);
    row("NLopt SLSQP", slsqp);
    gradient_line();
    std::printf("largest relative cost gap, ours vs the best of the three: %.3g\n", max_gap);
    if (max_gap > 0.0) {
      std::printf(
          "  at instance %zu (%s after %d outer, %d SQP iterations): ours %.10g, IPOPT "
          "%.10g, SLSQP %.10g; %d instances above %.0e\n",
          ids[worst], to_string(effort[worst].status), effort[worst].outer, effort[worst].sqp,
          ours_cost[worst], ipopt_cost[worst], slsqp_cost[worst], above_target, gap_threshold);
    }
    std::printf("reference failures: IPOPT %d, SLSQP %d\n", ipopt_run.failures, slsqp_run.failures);

    print_effort(ours, effort, ids);

    // every instance above the threshold: another local minimum, or ours short of one
    std::vector<size_t> positions;
    std::vector<OwnSegments> own;
    const std::vector<bench::GapCase> gaps = check_gaps(ocp, instances, ids, ours_result, ipopt_run,
                                                        slsqp_run, gap_threshold, positions, own);
    print_gaps(gaps, positions, own, ours_result, instances, effort, gap_threshold);

    json prototype_summary = json::array();
    if (prototype) {
      for (bool end_as_bound : {false, true}) {
        prototype_summary.push_back(compare_prototype(ocp, instances, ids, options, ours_result,
                                                      effort, ipopt_run, slsqp_run, gap_threshold,
                                                      end_as_bound));
      }
    }

    if (!json_file.empty()) {
      summary["ipopt"] = ipopt.summary();
      summary["slsqp"] = slsqp.summary();
      summary["max_rel_cost_gap"] = max_gap;
      summary["gap_threshold"] = gap_threshold;
      summary["above_gap_threshold"] = above_target;
      summary["gap_check"] = gaps_json(gaps, positions, own, effort);
      if (prototype) summary["prototype"] = prototype_summary;
      std::ofstream(json_file) << summary.dump(2) << "\n";
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppfc-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
