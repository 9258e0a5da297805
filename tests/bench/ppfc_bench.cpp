// ppfc-bench: replays OCP instances recorded from a closed-loop run of the
// controller (by default the testbed's nominal scenario, MuJoCo plant and
// all; --kinematic for the unit tests' kinematic loop along a curved path)
// and times, on the same instances, our solver (Algorithm 2 + SQP), IPOPT,
// NLopt's SLSQP and our solver with finite-difference gradients.
//
//   ppfc-bench [--scenario FILE | --kinematic] [--json FILE] [--dump FILE] [--repeat R]

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "kinematic_loop.hpp"
#include "ppfc/sqp_solver.hpp"
#include "reference_solvers.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/mujoco_handles.hpp"

namespace {

using namespace ppfc;
using nlohmann::json;

// one solve of the closed loop, as the controller saw it
struct Instance {
  OcpInput input;
  Eigen::VectorXd warm_start;  // the shifted previous solution
  Eigen::VectorXd mu;          // what the controller applied
  Eigen::VectorXi k_hat;       // the final segment sequence
};

// the OCPs the controller solved while printing a testbed scenario
std::vector<Instance> record_scenario(const std::string& file, std::unique_ptr<Ocp>& ocp) {
  const app::World world = app::build_world(app::load_scenario(file));
  std::vector<Instance> out;
  app::RunOptions options;
  options.quiet = true;
  options.on_print_step = [&](const PathFollowingController& controller, const StepResult& r) {
    if (r.status != StepStatus::ok) return;
    if (!ocp) ocp = std::make_unique<Ocp>(controller.ocp());
    out.push_back({controller.last_input(), controller.warm_start(), controller.solution(),
                   controller.last_input().k_hat});
  };
  const app::RunResult run = app::run_world(world, options);
  std::fprintf(stderr, "%s: %s, %zu instances\n", file.c_str(), run.metrics.outcome.c_str(),
               out.size());
  if (!ocp) throw std::runtime_error(file + ": the run solved no OCP");
  return out;
}

std::vector<Instance> record_closed_loop(const test::CurvedPathCase& c) {
  PathFollowingController controller(c.model, c.path, {},
                                     std::make_unique<LayerHeightController>());
  std::vector<Instance> out;
  test::run_kinematic_loop(controller, c, 5000, [&](const test::LoopSample& s) {
    if (s.step.status != StepStatus::ok) return;
    out.push_back({controller.last_input(), controller.warm_start(), controller.solution(),
                   controller.last_input().k_hat});
  });
  return out;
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

// Algorithm 2 on every instance in recorded order (so the QP's warm start
// sees the sequence the controller saw); the fastest of `repeat` passes
// iterations of one solve, to see where the time of the slow ones goes
struct Effort {
  int outer = 0, sqp = 0, qp = 0;
  SolveStatus status = SolveStatus::converged;
};

Timing time_ours(const Ocp& ocp, const std::vector<Instance>& instances, SolverOptions options,
                 GradientMode mode, int repeat, std::vector<double>* costs,
                 std::vector<Effort>* effort = nullptr) {
  options.gradient = mode;
  SqpSolver solver(ocp, options);
  Timing t;
  t.us.assign(instances.size(), 1e300);
  if (costs) costs->assign(instances.size(), 0.0);
  Eigen::VectorXd mu(ocp.num_variables());
  for (int r = 0; r < repeat; ++r) {
    solver.clear_warm_start();
    for (size_t i = 0; i < instances.size(); ++i) {
      OcpInput in = instances[i].input;
      mu = instances[i].warm_start;
      const SolveStats& st = solver.solve(in, mu);
      t.us[i] = std::min(t.us[i], 1e6 * st.solve_time_s);
      if (effort && r == 0) {
        effort->resize(instances.size());
        (*effort)[i] = {st.outer_iterations, st.sqp_iterations, st.qp_iterations, st.status};
      }
      if (costs && r == 0) {
        // the cost with the recorded k_hat, the problem the references solve
        in.k_hat = instances[i].k_hat;
        OcpWorkspace ws(ocp.dof(), ocp.horizon());
        (*costs)[i] = ocp.cost(in, mu, ws);
      }
    }
  }
  return t;
}

template <typename Solve>
Timing time_reference(const std::vector<Instance>& instances, Solve solve,
                      std::vector<double>& costs, int& failures) {
  Timing t;
  costs.clear();
  for (const Instance& inst : instances) {
    OcpInput in = inst.input;
    in.k_hat = inst.k_hat;
    const reference::ReferenceResult r = solve(in, inst.warm_start);
    t.us.push_back(1e6 * r.time_s);
    costs.push_back(r.converged ? r.cost : 1e300);
    if (!r.converged) ++failures;
  }
  return t;
}

json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// the 4x4 transform from the DH flange frame to the tool frame: the flange
// is 0.107 m along the last joint's z (docs/panda.md)
Eigen::Matrix4d flange_to_tool(const RobotModel& model) {
  Eigen::Isometry3d last_to_flange = Eigen::Isometry3d::Identity();
  last_to_flange.translation().z() = 0.107;
  return (last_to_flange.inverse() * model.tool_offset()).matrix();
}

void write_dump(const std::string& file, const Ocp& ocp, const std::vector<Instance>& instances) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file);
  const CostGains& g = ocp.config().gains;
  const Eigen::Matrix4d T = flange_to_tool(ocp.model());
  std::vector<std::vector<double>> T_rows;
  for (int r = 0; r < 4; ++r) T_rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  for (const Instance& inst : instances) {
    const int k0 = inst.input.k0;
    const int last = std::min(inst.k_hat.maxCoeff() + 2, ocp.path().size() - 1);
    json points = json::array(), normals = json::array();
    for (int k = k0; k <= last; ++k) {
      points.push_back(vec(ocp.path().point(k)));
      normals.push_back(vec(ocp.path().normal(k)));
    }
    std::vector<int> k_hat;
    for (int i = 0; i < inst.k_hat.size(); ++i) k_hat.push_back(inst.k_hat(i) - k0);
    OcpInput in = inst.input;
    in.k_hat = inst.k_hat;
    json line = {{"hp", ocp.horizon()},
                 {"dt", ocp.config().dt},
                 {"q0", vec(inst.input.q0)},
                 {"qd0", vec(inst.input.qd0)},
                 {"u0", vec(inst.input.u0)},
                 {"k0", 0},
                 {"path", {{"points", points}, {"normals", normals}}},
                 {"gains",
                  {{"k_u", g.k_u},
                   {"k_du", g.k_du},
                   {"k_qd", g.k_qd},
                   {"k_d", g.k_d},
                   {"k_a", g.k_a},
                   {"k_v", g.k_v},
                   {"pd_dot", g.pd_dot}}},
                 {"q_min", vec(ocp.model().q_min())},
                 {"q_max", vec(ocp.model().q_max())},
                 {"qd_max", vec(ocp.model().qd_max())},
                 {"flange_to_tool", T_rows},
                 {"k_hat", k_hat},
                 {"mu", vec(inst.mu)},
                 {"cost", ocp.cost(in, inst.mu, ws)}};
    out << line.dump() << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ppfc-bench: solve times of the PPFC's OCP against IPOPT and SLSQP"};
  std::string json_file, dump_file;
  int repeat = 3;
  app.add_option("--json", json_file, "write the summary as JSON");
  app.add_option("--dump", dump_file, "write the instances, one JSON object per line");
  app.add_option("--repeat", repeat, "passes over the instances for our solver (fastest kept)")
      ->check(CLI::PositiveNumber);
  SolverOptions options;  // the controller's defaults unless changed here
  app.add_option("--step-tolerance", options.step_tolerance, "SQP step tolerance, rad/s^2")
      ->capture_default_str();
  app.add_option("--decrease-tolerance", options.decrease_tolerance,
                 "SQP predicted-decrease tolerance, relative to 1 + |J|")
      ->capture_default_str();
  app.add_option("--max-sqp-iterations", options.max_sqp_iterations, "SQP iterations per solve")
      ->capture_default_str();
  app.add_option("--stall-tolerance", options.stall_tolerance,
                 "a backtracked SQP step decreasing J by less than this, relative to 1 + |J|, "
                 "ends the SQP")
      ->capture_default_str();
  std::string scenario = std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml";
  bool kinematic = false;
  app.add_option("--scenario", scenario, "record the instances from this testbed run")
      ->capture_default_str();
  app.add_flag("--kinematic", kinematic,
               "record them from the kinematic loop of the unit tests instead (a curved path)");
  CLI11_PARSE(app, argc, argv);

  try {
    app::install_mujoco_error_handler();
    std::unique_ptr<Ocp> recorded;
    std::vector<Instance> instances;
    if (kinematic) {
      // a closed loop along a curved path through a 2 mm calibration error
      const test::CurvedPathCase c = test::calibrated_curved_path_case();
      instances = record_closed_loop(c);
      recorded = std::make_unique<Ocp>(c.model, c.path, OcpConfig{});
    } else {
      instances = record_scenario(scenario, recorded);
    }
    const Ocp& ocp = *recorded;
    std::fprintf(stderr, "recorded %zu instances (h_p = %d, n = %d)\n", instances.size(),
                 ocp.horizon(), ocp.dof());

    std::vector<double> ours_cost, ipopt_cost, slsqp_cost;
    int ipopt_failures = 0, slsqp_failures = 0;
    std::vector<Effort> effort;
    const Timing ours =
        time_ours(ocp, instances, options, GradientMode::analytic, repeat, &ours_cost, &effort);
    const Timing fd =
        time_ours(ocp, instances, options, GradientMode::finite_difference, repeat, nullptr);
    const Timing ipopt = time_reference(
        instances,
        [&](const OcpInput& in, const Eigen::VectorXd& mu0) {
          return reference::solve_with_ipopt(ocp, in, mu0);
        },
        ipopt_cost, ipopt_failures);
    const Timing slsqp = time_reference(
        instances,
        [&](const OcpInput& in, const Eigen::VectorXd& mu0) {
          return reference::solve_with_slsqp(ocp, in, mu0);
        },
        slsqp_cost, slsqp_failures);

    // how far our cost is above the best of the three
    double max_gap = 0.0;
    size_t worst = 0;
    int above_target = 0;  // instances with a gap above 1e-6
    for (size_t i = 0; i < instances.size(); ++i) {
      const double best = std::min({ours_cost[i], ipopt_cost[i], slsqp_cost[i]});
      const double gap = (ours_cost[i] - best) / std::max(std::abs(best), 1e-12);
      if (gap > 1e-6) ++above_target;
      if (gap > max_gap) {
        max_gap = gap;
        worst = i;
      }
    }

    std::printf("%zu instances, h_p = %d, n = %d, one core\n", instances.size(), ocp.horizon(),
                ocp.dof());
    std::printf("%-28s %10s %10s %10s %10s\n", "solver", "median us", "p90 us", "p99 us", "max us");
    auto row = [](const char* name, const Timing& t) {
      std::printf("%-28s %10.1f %10.1f %10.1f %10.1f\n", name, t.percentile(0.5), t.percentile(0.9),
                  t.percentile(0.99), t.percentile(1.0));
    };
    row("ours (analytic gradient)", ours);
    row("ours (finite differences)", fd);
    row("IPOPT (L-BFGS)", ipopt);
    row("NLopt SLSQP", slsqp);
    std::printf("analytic vs finite-difference gradient: median %.0f %% less time\n",
                100.0 * (1.0 - ours.percentile(0.5) / fd.percentile(0.5)));
    std::printf("largest relative cost gap, ours vs the best of the three: %.3g\n", max_gap);
    if (max_gap > 0.0) {
      std::printf(
          "  at instance %zu (%s after %d outer, %d SQP iterations): ours %.10g, IPOPT "
          "%.10g, SLSQP %.10g; %d instances above 1e-6\n",
          worst, to_string(effort[worst].status), effort[worst].outer, effort[worst].sqp,
          ours_cost[worst], ipopt_cost[worst], slsqp_cost[worst], above_target);
    }
    std::printf("reference failures: IPOPT %d, SLSQP %d\n", ipopt_failures, slsqp_failures);

    // where the time goes: iterations of the slowest 1 % against the rest
    const double p99 = ours.percentile(0.99);
    auto effort_line = [&](const char* name, bool slow) {
      double n = 0, outer = 0, sqp = 0, qp = 0, us = 0;
      for (size_t i = 0; i < instances.size(); ++i) {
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
          "us "
          "per SQP iteration\n",
          name, n, outer / n, sqp / n, qp / n, us / std::max(sqp, 1.0));
    };
    effort_line("ours, slowest 1 %", true);
    for (size_t i = 0; i < instances.size(); ++i) {
      if (ours.us[i] >= p99) {
        std::printf("  instance %zu: %.0f us, %s after %d outer, %d SQP iterations\n", i,
                    ours.us[i], to_string(effort[i].status), effort[i].outer, effort[i].sqp);
      }
    }
    effort_line("ours, the other 99 %", false);

    if (!json_file.empty()) {
      json summary = {
          {"instances", instances.size()}, {"horizon", ocp.horizon()},   {"dof", ocp.dof()},
          {"ours", ours.summary()},        {"ipopt", ipopt.summary()},   {"slsqp", slsqp.summary()},
          {"fd_gradient", fd.summary()},   {"max_rel_cost_gap", max_gap}};
      std::ofstream(json_file) << summary.dump(2) << "\n";
    }
    if (!dump_file.empty()) write_dump(dump_file, ocp, instances);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppfc-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
