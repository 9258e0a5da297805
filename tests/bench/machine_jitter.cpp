// ppfc-jitter: what this machine takes from a fixed piece of work, the probe
// that the deadline mode's bound (no solve over 80 us with a 50 us deadline)
// is read against. A solve that overruns where the same arithmetic, repeated
// identically, overruns as often is the machine's time, not the solver's.
//
// The work: the dense Cholesky factorisation and solve of one fixed 56 x 56
// positive definite matrix (the size of the controller's QP), repeated to
// about --work-us, in storage allocated once. A cycle is the work, then a
// spin to --period-us (the closed loop's control step at about 100x real
// time), --cycles of them (the nominal run's solves); each run prints the
// work's time percentiles, how many cycles took over --bound-us, when they
// came, and the involuntary context switches of the run.
//
//   ppfc-jitter [--work-us 30] [--period-us 100] [--cycles 8300] [--bound-us 80] [--runs 1]
//   e.g. chrt -f 50 taskset -c 1 ppfc-jitter --runs 6

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// the fixed work: `repeats` factorisations and solves of H, the same every time
class FixedWork {
 public:
  FixedWork() : h_(kSize, kSize), b_(kSize), x_(kSize), llt_(kSize) {
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(kSize, kSize);
    h_ = a * a.transpose() + kSize * Eigen::MatrixXd::Identity(kSize, kSize);
    b_.setOnes();
  }
  // a checksum of the solutions, so that the compiler keeps the work
  double run(int repeats) {
    double sum = 0.0;
    for (int r = 0; r < repeats; ++r) {
      llt_.compute(h_);
      x_ = b_;
      llt_.solveInPlace(x_);
      sum += x_(r % kSize);
    }
    return sum;
  }

 private:
  static constexpr int kSize = 56;
  Eigen::MatrixXd h_;
  Eigen::VectorXd b_, x_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

long involuntary_switches() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_nivcsw;
}

double percentile(std::vector<double> v, double p) {
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// repeats whose median time is about work_us
int calibrate(FixedWork& work, double work_us, double& checksum) {
  std::vector<double> once(201);
  for (double& t : once) {
    const auto t0 = Clock::now();
    checksum += work.run(1);
    t = us_since(t0);
  }
  return std::max(1, static_cast<int>(work_us / percentile(once, 0.5) + 0.5));
}

struct Options {
  double work_us = 30.0, period_us = 100.0, bound_us = 80.0;
  int cycles = 8300, runs = 1;
};

void probe(FixedWork& work, int repeats, const Options& o, int run, double& checksum) {
  std::vector<double> times(static_cast<std::size_t>(o.cycles));
  std::vector<std::pair<double, double>> over;  // (ms since the start, us)
  const long switches = involuntary_switches();
  const auto start = Clock::now();
  for (int c = 0; c < o.cycles; ++c) {
    const auto cycle = Clock::now();
    checksum += work.run(repeats);
    const double t = us_since(cycle);
    times[static_cast<std::size_t>(c)] = t;
    if (t > o.bound_us) over.push_back({1e-3 * us_since(start) - 1e-3 * t, t});
    while (us_since(cycle) < o.period_us) {
    }
  }
  const long switched = involuntary_switches() - switches;
  std::printf(
      "run %d: work median %.1f p99 %.1f p99.9 %.1f max %.1f us; over %.0f us: %zu;"
      " involuntary context switches %ld\n",
      run, percentile(times, 0.5), percentile(times, 0.99), percentile(times, 0.999),
      *std::max_element(times.begin(), times.end()), o.bound_us, over.size(), switched);
  for (const auto& [at_ms, us] : over) std::printf("  at %.1f ms: %.1f us\n", at_ms, us);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("ppfc-jitter: the machine's time taken from a fixed piece of work");
  Options o;
  app.add_option("--work-us", o.work_us, "the work's median time, us")->check(CLI::PositiveNumber);
  app.add_option("--period-us", o.period_us, "a cycle: the work, then a spin to this, us")
      ->check(CLI::PositiveNumber);
  app.add_option("--cycles", o.cycles, "cycles per run")->check(CLI::Range(1, 100000000));
  app.add_option("--bound-us", o.bound_us, "count the cycles whose work took over this, us")
      ->check(CLI::PositiveNumber);
  app.add_option("--runs", o.runs, "runs, each of --cycles")->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  FixedWork work;
  double checksum = 0.0;
  const int repeats = calibrate(work, o.work_us, checksum);
  std::printf("the work: %d factorisations and solves of a 56 x 56 matrix; %d cycles of %.0f us\n",
              repeats, o.cycles, o.period_us);
  for (int run = 1; run <= o.runs; ++run) probe(work, repeats, o, run, checksum);
  std::printf("(checksum %.6g)\n", checksum);
  return 0;
}
