#pragma once

// The optimiser of ppfc-sim tune, apart from the simulator: NLopt's local
// derivative-free methods on an objective of a few bounded parameters. It
// works in normalised coordinates (each parameter mapped onto [0, 1],
// through log10 for a log scale), is deterministic (nlopt::srand(seed), no
// clock), and replays a history of earlier evaluations so that an
// interrupted tune continues where it stopped.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ppfc/error.hpp"

namespace ppfc::app {

// one parameter's bounds and starting value (clipped into the bounds)
struct ParameterBound {
  double min = 0, max = 1;
  bool log = false;  // normalised through log10: min must be > 0
  double start = 0;
};
using Bounds = std::vector<ParameterBound>;

// the normalised coordinate of a value, and back (clipped into [0, 1] and
// into [min, max])
double to_unit(const ParameterBound& b, double value);
double from_unit(const ParameterBound& b, double u);

struct Evaluation {
  double objective = 0;  // what the optimiser minimises; infeasible_objective() when infeasible
  bool feasible = true;
  double violation = 0;          // how far the limits are broken (0 when feasible)
  std::vector<double> recorded;  // the metrics recorded with it (history.csv)
};

// the objective of an infeasible evaluation: above any feasible one and
// growing with the violation, so that derivative-free methods see a slope
inline constexpr double kInfeasiblePenalty = 1e6;
double infeasible_objective(double violation);

struct HistoryRecord {
  std::vector<double> x;  // parameter values (not normalised)
  Evaluation evaluation;
};

// what minimize throws when the optimiser asks for another point than the
// cached history holds: the history was made by another tune
struct ReplayError : Error {
  using Error::Error;
};

// earlier evaluations, in order: minimize replays them instead of calling the
// objective, and throws ReplayError when the optimiser asks for another point
struct HistoryCache {
  std::vector<HistoryRecord> records;
};

enum class Algorithm { bobyqa, sbplx, neldermead, cobyla };

struct TuneOptions {
  Algorithm algorithm = Algorithm::bobyqa;
  int max_evaluations = 40;
  std::uint64_t seed = 1;
  double initial_step = 0.1;       // normalised
  double xtol = 1e-6;              // normalised: stop when a step moves every coordinate less
  std::vector<std::string> names;  // of the parameters, for messages (optional)
  // after each evaluation, replayed or not (index from 0)
  std::function<void(int index, const HistoryRecord&, bool replayed)> on_evaluation;
};

struct TuneResult {
  std::vector<HistoryRecord> history;
  int best = -1;     // index into history: the lowest feasible objective, else the lowest
  int replayed = 0;  // evaluations taken from the cache
  std::string stop;  // why NLopt stopped
};

// index of the best record: lowest objective among the feasible ones, the
// earliest on a tie; the lowest of all when none is feasible; -1 when empty
int best_record(const std::vector<HistoryRecord>& history);

// Minimises f over the bounds from their starts, at most max_evaluations
// calls (the cap is applied outside NLopt, so the points do not depend on
// it: a run capped at 10 then resumed gives the points of one run). An
// exception thrown by f stops the optimisation and is rethrown.
TuneResult minimize(const std::function<Evaluation(const std::vector<double>& x)>& f,
                    const Bounds& bounds, const TuneOptions& options,
                    const HistoryCache* cache = nullptr);

}  // namespace ppfc::app
