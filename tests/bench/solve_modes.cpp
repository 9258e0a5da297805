#include "solve_modes.hpp"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ppfc::bench {

namespace {

const char* mode_name(SolveMode mode) {
  switch (mode) {
    case SolveMode::converged:
      return "converged";
    case SolveMode::rti:
      return "rti";
    case SolveMode::deadline:
      return "deadline";
  }
  return "unknown";
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = p * (v.size() - 1);
  const size_t lo = static_cast<size_t>(pos), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

// J at mu with mu's own segment sequence
double own_cost(const Ocp& ocp, const OcpInput& input, const Eigen::VectorXd& mu,
                OcpWorkspace& ws) {
  OcpInput in = input;
  ocp.update_segments(in, mu, ws);
  return ocp.cost(in, mu, ws);
}

// the thread's CPU time, us, and its involuntary context switches so far
struct ThreadClock {
  double cpu_us = 0.0;
  long switched = 0;
};
ThreadClock thread_clock() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return {1e6 * ts.tv_sec + 1e-3 * ts.tv_nsec, usage.ru_nivcsw};
}

// one pass of one mode over the instances; each mu and stats into the run
void pass(SqpSolver& solver, const std::vector<Instance>& instances, bool first, ModeRun& run,
          std::vector<Eigen::VectorXd>& mus) {
  solver.clear_warm_start();
  Eigen::VectorXd mu(solver.ocp().num_variables());
  for (size_t i = 0; i < instances.size(); ++i) {
    const Instance& inst = instances[i];
    mu = inst.warm_start;
    SolveStats st;
    const ThreadClock before = thread_clock();
    if (run.mode == SolveMode::rti) {
      solver.prepare(inst.input, mu);
      st = solver.feedback(inst.input, mu);
    } else {
      st = solver.solve(inst.input, mu);
    }
    const ThreadClock after = thread_clock();
    run.cpu_us.push_back(after.cpu_us - before.cpu_us);
    run.preempted.push_back(after.switched > before.switched);
    run.status.push_back(st.status);
    run.sqp_iterations.push_back(st.sqp_iterations);
    run.qp_iterations.push_back(st.qp_iterations);
    run.solve_us.push_back(1e6 * st.solve_time_s);
    run.feedback_us.push_back(1e6 * st.feedback_time_s);
    run.fastest_us[i] = std::min(run.fastest_us[i], 1e6 * st.solve_time_s);
    if (!first) continue;
    run.qp_limit += st.status == SolveStatus::qp_limit;
    run.two_iterations += st.sqp_iterations > 1;
    run.unusable += !usable(st.status);
    mus[i] = usable(st.status) ? mu : inst.warm_start;
  }
}

}  // namespace

OverBound over_bound(const ModeRun& run, double bound_us) {
  OverBound out;
  out.bound_us = bound_us;
  for (size_t i = 0; i < run.solve_us.size(); ++i) {
    const bool over = run.solve_us[i] > bound_us, preempted = run.preempted[i];
    out.preempted += preempted;
    out.over += over;
    out.over_preempted += over && preempted;
    // the CPU time includes the clocks' own reads, a few us
    out.over_in_cpu += over && run.cpu_us[i] > bound_us;
    if (!preempted) out.max_not_preempted_us = std::max(out.max_not_preempted_us, run.solve_us[i]);
  }
  return out;
}

std::vector<ModeRun> run_modes(const Ocp& ocp, const std::vector<Instance>& instances,
                               const SolverOptions& options, int repeat) {
  std::vector<ModeRun> runs;
  std::vector<SqpSolver> solvers;
  std::vector<std::vector<Eigen::VectorXd>> mus;
  for (SolveMode mode : {SolveMode::converged, SolveMode::rti, SolveMode::deadline}) {
    SolverOptions o = options;
    o.mode = mode;
    solvers.emplace_back(ocp, o);
    runs.push_back({});
    runs.back().mode = mode;
    runs.back().fastest_us.assign(instances.size(), 1e300);
    mus.emplace_back(instances.size());
  }
  // the modes alternate pass by pass, so that the machine's speed is shared
  for (int r = 0; r < repeat; ++r) {
    for (size_t m = 0; m < runs.size(); ++m) pass(solvers[m], instances, r == 0, runs[m], mus[m]);
  }
  OcpWorkspace ws(ocp.dof(), ocp.horizon());
  for (size_t i = 0; i < instances.size(); ++i) {
    const double converged = own_cost(ocp, instances[i].input, mus[0][i], ws);
    const double warm = own_cost(ocp, instances[i].input, instances[i].warm_start, ws);
    const double gain = std::max(warm - converged, 1e-12 * std::max(1.0, std::abs(converged)));
    for (size_t m = 0; m < runs.size(); ++m) {
      const double above = own_cost(ocp, instances[i].input, mus[m][i], ws) - converged;
      runs[m].cost_above.push_back(above);
      runs[m].gain_missed.push_back(above / gain);
    }
  }
  return runs;
}

void print_modes(const std::vector<ModeRun>& runs, double deadline_s, int repeat) {
  std::printf(
      "solve modes over %zu instances, %d passes alternating the modes (deadline %.0f us); "
      "times of every solve of every pass, and (fastest) each instance's fastest pass:\n",
      runs.empty() ? size_t{0} : runs[0].fastest_us.size(), repeat, 1e6 * deadline_s);
  std::printf("%-22s %9s %9s %9s %9s %9s | %9s %9s | %6s %8s\n", "mode", "median us", "p90", "p99",
              "p99.9", "max", "fb p99", "fb max", "QP cap", "unusable");
  for (const ModeRun& r : runs) {
    for (int fastest = 0; fastest < 2; ++fastest) {
      const std::vector<double>& t = fastest ? r.fastest_us : r.solve_us;
      char name[32];
      std::snprintf(name, sizeof name, "%s%s", mode_name(r.mode), fastest ? " (fastest)" : "");
      std::printf("%-22s %9.1f %9.1f %9.1f %9.1f %9.1f | %9.1f %9.1f | %6d %8d\n", name,
                  percentile(t, 0.5), percentile(t, 0.9), percentile(t, 0.99), percentile(t, 0.999),
                  percentile(t, 1.0), percentile(r.feedback_us, 0.99),
                  percentile(r.feedback_us, 1.0), r.qp_limit, r.unusable);
    }
  }
  std::printf(
      "solves over a bound: how many, how many of them the kernel preempted (ru_nivcsw), how "
      "many took that long in thread CPU time; all solves preempted; the slowest not preempted\n");
  for (const ModeRun& r : runs) {
    for (double bound_us : {80.0, 200.0}) {
      const OverBound b = over_bound(r, bound_us);
      std::printf(
          "%-10s over %3.0f us: %5d, preempted %5d, in CPU time %5d | preempted %5d of %zu"
          " | max not preempted %8.1f us\n",
          mode_name(r.mode), bound_us, b.over, b.over_preempted, b.over_in_cpu, b.preempted,
          r.solve_us.size(), b.max_not_preempted_us);
    }
    std::printf("%-10s solves of two SQP iterations or more (first pass): %d\n", mode_name(r.mode),
                r.two_iterations);
  }
  std::printf(
      "cost above the converged solve's (J with each point's own segments): median, p99, max; and "
      "as a share of the converged solve's gain over the warm start: median, p99\n");
  for (const ModeRun& r : runs) {
    std::printf("%-22s %12.3g %12.3g %12.3g | %10.3g %10.3g\n", mode_name(r.mode),
                percentile(r.cost_above, 0.5), percentile(r.cost_above, 0.99),
                percentile(r.cost_above, 1.0), percentile(r.gain_missed, 0.5),
                percentile(r.gain_missed, 0.99));
  }
}

void write_solves_csv(const std::string& file, const std::vector<ModeRun>& runs,
                      const std::vector<size_t>& ids) {
  std::FILE* out = std::fopen(file.c_str(), "w");
  if (!out) throw std::runtime_error("--solves: cannot write " + file);
  std::fprintf(out,
               "mode,pass,instance,solve_us,feedback_us,cpu_us,preempted,status,sqp_iterations,"
               "qp_iterations\n");
  for (const ModeRun& r : runs) {
    for (size_t s = 0; s < r.solve_us.size(); ++s) {
      const size_t pass = s / ids.size(), i = s % ids.size();
      std::fprintf(out, "%s,%zu,%zu,%.3f,%.3f,%.3f,%d,%s,%d,%d\n", mode_name(r.mode), pass + 1,
                   ids[i], r.solve_us[s], r.feedback_us[s], r.cpu_us[s], r.preempted[s] ? 1 : 0,
                   to_string(r.status[s]), r.sqp_iterations[s], r.qp_iterations[s]);
    }
  }
  std::fclose(out);
}

namespace {

nlohmann::json over_bound_json(const ModeRun& r) {
  nlohmann::json out = nlohmann::json::array();
  for (double bound_us : {80.0, 200.0}) {
    const OverBound b = over_bound(r, bound_us);
    out.push_back({{"bound_us", b.bound_us},
                   {"over", b.over},
                   {"over_preempted", b.over_preempted},
                   {"over_in_cpu_time", b.over_in_cpu},
                   {"preempted", b.preempted},
                   {"max_not_preempted_us", b.max_not_preempted_us}});
  }
  return out;
}

}  // namespace

nlohmann::json modes_json(const std::vector<ModeRun>& runs, double deadline_s, int repeat) {
  nlohmann::json out = {{"deadline_us", 1e6 * deadline_s}, {"passes", repeat}};
  for (const ModeRun& r : runs) {
    auto summary = [](const std::vector<double>& v) {
      return nlohmann::json{{"median", percentile(v, 0.5)},
                            {"p90", percentile(v, 0.9)},
                            {"p99", percentile(v, 0.99)},
                            {"p999", percentile(v, 0.999)},
                            {"max", percentile(v, 1.0)}};
    };
    out[mode_name(r.mode)] = {{"solve_us", summary(r.solve_us)},
                              {"fastest_us", summary(r.fastest_us)},
                              {"feedback_us", summary(r.feedback_us)},
                              {"cost_above_converged", summary(r.cost_above)},
                              {"gain_missed", summary(r.gain_missed)},
                              {"cpu_us", summary(r.cpu_us)},
                              {"over_bound", over_bound_json(r)},
                              {"qp_limit", r.qp_limit},
                              {"two_iterations_or_more", r.two_iterations},
                              {"unusable", r.unusable}};
  }
  return out;
}

}  // namespace ppfc::bench
