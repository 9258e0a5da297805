#pragma once

// ppfc-bench --modes: the recorded instances solved in each SolveMode, in
// recorded order (so that the QP's warm start sees the sequence the
// controller saw), the modes alternating pass by pass in one sitting:
//   converged  Algorithm 2 as the controller ran it;
//   rti        prepare() at the instance's x0 and warm start, then
//              feedback() (the replay has no prediction error: the feedback
//              does the same work for any);
//   deadline   Algorithm 2 cut at the deadline.
// Each mode's solve times (and rti's feedback phase) over every solve of
// every pass, and its cost against the converged solve's: J (3) at each
// mode's mu with that mu's own segment sequence (Algorithm 1 along it, as
// Algorithm 2 judges a point), above the converged solve's, absolutely and
// as a share of what the converged solve gained over the warm start.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "instance_dump.hpp"
#include "ppfc/sqp_solver.hpp"

namespace ppfc::bench {

struct ModeRun {
  SolveMode mode = SolveMode::converged;
  std::vector<double> solve_us, feedback_us;  // every solve of every pass
  // per solve of every pass: the thread's CPU time across it (the kernel's
  // clock, read outside the solve's own timing), and whether the kernel
  // switched the thread out involuntarily during it (getrusage's ru_nivcsw)
  std::vector<double> cpu_us;
  std::vector<char> preempted;
  // per solve of every pass: its status, SQP and QP iterations (all of its QPs')
  std::vector<SolveStatus> status;
  std::vector<int> sqp_iterations, qp_iterations;
  std::vector<double> fastest_us;   // per instance, the fastest pass
  std::vector<double> cost_above;   // J - J_converged, per instance (first pass)
  std::vector<double> gain_missed;  // that over J_warm - J_converged
  int qp_limit = 0, unusable = 0;   // first pass
  int two_iterations = 0;           // first pass: solves of more than one SQP iteration
};

// what the solves over a time bound were: how many, how many of them the
// kernel preempted, how many took that long in CPU time, and the slowest
// solve that was not preempted
struct OverBound {
  double bound_us = 0.0;
  int over = 0, over_preempted = 0, over_in_cpu = 0, preempted = 0;
  double max_not_preempted_us = 0.0;
};
OverBound over_bound(const ModeRun& run, double bound_us);

// options: the controller's solver options (their mode is set per run)
std::vector<ModeRun> run_modes(const Ocp& ocp, const std::vector<Instance>& instances,
                               const SolverOptions& options, int repeat);

void print_modes(const std::vector<ModeRun>& runs, double deadline_s, int repeat);
// every solve of every run as CSV: mode, pass, instance (its number in the
// recorded run, ids), the times, preempted, status and iterations
void write_solves_csv(const std::string& file, const std::vector<ModeRun>& runs,
                      const std::vector<size_t>& ids);
nlohmann::json modes_json(const std::vector<ModeRun>& runs, double deadline_s, int repeat);

}  // namespace ppfc::bench
