#include "tune/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <nlopt.hpp>

#include "common/text.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  switch (a) {
    case Algorithm::bobyqa:
      return nlopt::LN_BOBYQA;
    case Algorithm::sbplx:
      return nlopt::LN_SBPLX;
    case Algorithm::neldermead:
      return nlopt::LN_NELDERMEAD;
    case Algorithm::cobyla:
      return nlopt::LN_COBYLA;
  }
  return nlopt::LN_BOBYQA;
}

const char* result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "objective target reached";
    case nlopt::FTOL_REACHED:
      return "objective tolerance reached";
    case nlopt::XTOL_REACHED:
      return "step tolerance reached (converged)";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED:
      return "time limit reached";
    default:
      return "stopped";
  }
}

// what the NLopt callback works on
struct State {
  const std::function<Evaluation(const std::vector<double>&)>& f;
  const Bounds& bounds;
  const TuneOptions& options;
  const HistoryCache* cache;
  nlopt::opt& opt;
  std::vector<double> start;  // normalised
  TuneResult result;
  std::exception_ptr error;
  bool capped = false;
};

// the cached record must be the very point asked for, bit for bit
void check_replay(const HistoryRecord& cached, const std::vector<double>& x, std::size_t index,
                  const std::vector<std::string>& names) {
  if (cached.x.size() != x.size()) {
    throw ReplayError("replaying the history: evaluation " + std::to_string(index) + " has " +
                      std::to_string(cached.x.size()) + " parameters, the tune has " +
                      std::to_string(x.size()));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::memcmp(&cached.x[i], &x[i], sizeof(double)) == 0) continue;
    const std::string name = i < names.size() ? names[i] : "parameter " + std::to_string(i);
    throw ReplayError("replaying the history: evaluation " + std::to_string(index) + ", " + name +
                      ": the optimiser asks for " + full_precision(x[i]) + ", the history holds " +
                      full_precision(cached.x[i]) +
                      "; the history was made by another tune (file, bounds, algorithm, seed or "
                      "program changed)");
  }
}

double callback(const std::vector<double>& u, std::vector<double>& /*grad*/, void* data) {
  State& s = *static_cast<State*>(data);
  const std::size_t index = s.result.history.size();
  if (s.error || static_cast<int>(index) >= s.options.max_evaluations) {
    s.capped = !s.error;
    s.opt.force_stop();
    return HUGE_VAL;
  }
  try {
    HistoryRecord r;
    r.x.resize(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      // a coordinate still at its start is the start's value exactly, not its round trip
      // through log10 (the paper's 6000 stays 6000 in tuned.yaml)
      r.x[i] = u[i] == s.start[i] ? std::clamp(s.bounds[i].start, s.bounds[i].min, s.bounds[i].max)
                                  : from_unit(s.bounds[i], u[i]);
    }
    bool replayed = false;
    if (s.cache && index < s.cache->records.size()) {
      check_replay(s.cache->records[index], r.x, index, s.options.names);
      r.evaluation = s.cache->records[index].evaluation;
      replayed = true;
      ++s.result.replayed;
    } else {
      r.evaluation = s.f(r.x);
      if (!std::isfinite(r.evaluation.objective)) {
        // NLopt's methods cannot work with NaN or infinity: the worst finite value
        r.evaluation.feasible = false;
        if (!std::isfinite(r.evaluation.violation)) r.evaluation.violation = 1e6;
        r.evaluation.objective = infeasible_objective(std::max(1.0, r.evaluation.violation));
      }
    }
    s.result.history.push_back(r);
    if (s.options.on_evaluation) s.options.on_evaluation(static_cast<int>(index), r, replayed);
    if (static_cast<int>(s.result.history.size()) >= s.options.max_evaluations) {
      s.capped = true;
      s.opt.force_stop();
    }
    return r.evaluation.objective;
  } catch (...) {
    s.error = std::current_exception();
    s.opt.force_stop();
    return HUGE_VAL;
  }
}

}  // namespace

double to_unit(const ParameterBound& b, double value) {
  const double v = std::clamp(value, b.min, b.max);
  const double u =
      b.log ? (std::log10(v) - std::log10(b.min)) / (std::log10(b.max) - std::log10(b.min))
            : (v - b.min) / (b.max - b.min);
  return std::clamp(u, 0.0, 1.0);
}

double from_unit(const ParameterBound& b, double u) {
  const double t = std::clamp(u, 0.0, 1.0);
  const double v =
      b.log ? std::pow(10.0, std::log10(b.min) + t * (std::log10(b.max) - std::log10(b.min)))
            : b.min + t * (b.max - b.min);
  return std::clamp(v, b.min, b.max);
}

double infeasible_objective(double violation) {
  return kInfeasiblePenalty * (1.0 + std::max(0.0, violation));
}

int best_record(const std::vector<HistoryRecord>& history) {
  int best = -1;
  for (std::size_t i = 0; i < history.size(); ++i) {
    const Evaluation& e = history[i].evaluation;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const Evaluation& b = history[best].evaluation;
    if ((e.feasible && !b.feasible) || (e.feasible == b.feasible && e.objective < b.objective))
      best = static_cast<int>(i);
  }
  return best;
}

TuneResult minimize(const std::function<Evaluation(const std::vector<double>& x)>& f,
                    const Bounds& bounds, const TuneOptions& options, const HistoryCache* cache) {
  const unsigned n = static_cast<unsigned>(bounds.size());
  if (n == 0) throw Error("tune: no parameters to tune");
  if (options.algorithm == Algorithm::bobyqa && n < 2) {
    throw Error("tune: bobyqa needs at least 2 parameters; use sbplx, neldermead or cobyla");
  }
  for (const ParameterBound& b : bounds) {
    if (!(b.max > b.min) || (b.log && !(b.min > 0))) {
      throw Error("tune: bounds [" + full_precision(b.min) + ", " + full_precision(b.max) +
                  "] are not an interval" + (b.log ? " of positive numbers" : ""));
    }
  }
  nlopt::srand(static_cast<unsigned long>(options.seed));
  nlopt::opt opt(nlopt_algorithm(options.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(std::vector<double>(n, options.initial_step));
  opt.set_xtol_abs(options.xtol);
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) u[i] = to_unit(bounds[i], bounds[i].start);
  State state{f, bounds, options, cache, opt, u, {}, nullptr, false};
  opt.set_min_objective(callback, &state);

  double value = 0;
  if (options.max_evaluations > 0) {
    try {
      state.result.stop = result_text(opt.optimize(u, value));
    } catch (const nlopt::forced_stop&) {
      state.result.stop = "stopped";
    } catch (const nlopt::roundoff_limited&) {
      state.result.stop = "limited by roundoff";
    } catch (const std::exception& e) {
      if (!state.error) throw Error(std::string("tune: NLopt failed: ") + e.what());
    }
  }
  if (state.error) std::rethrow_exception(state.error);
  if (state.capped) state.result.stop = "evaluation budget reached";
  state.result.best = best_record(state.result.history);
  return state.result;
}

}  // namespace ppfc::app
