#pragma once

// The print, piece after piece: today's single path (one PrintPhase on
// World::path, exactly as before), or a region's or G-code's pieces
// (run/region_plan.hpp), each printed by a controller of its own on its own
// path, with a travel (run/travel_phase.hpp) between consecutive pieces. A
// piece's trace rows name World::path's segments (its k_hat offset by the
// piece's first point); travel rows are not extruding and name the link to
// the next piece. Lost path is judged within each piece against its own
// achievable path; a travel that does not arrive ends the run as
// approach_failed; the last piece's end completes the run.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "run/print_phase.hpp"
#include "run/travel_phase.hpp"
#include "run/world.hpp"

namespace ppfc::app {

class PrintSequence {
 public:
  PrintSequence(const World& w, PrintStepHook hook);

  // as PrintPhase::step, for the piece or the travel now under way
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const Eigen::Ref<const Eigen::VectorXd>& qd,
                              const SensorReading& reading, TraceRow& row);
  // after step, with the tool at p, the true gap under the nozzle (as
  // PrintPhase::outcome) at time t: the run's outcome if this step ends it
  std::optional<Outcome> outcome(const Eigen::Vector3d& p, double true_gap, double t);
  // the part of the extruding length done, 0 to 1
  double progress() const;
  // the pieces' solves cut by a cap, stalled or failed
  int solves_not_converged() const;
  // the layer printed now (0 first). The travel to a piece of the next layer
  // belongs to it once the nozzle has lifted: until then the nozzle sits on
  // the bead it has just laid, which is the top of the layer it leaves, not
  // yet the floor it is to print on.
  int layer() const;

 private:
  const World& w_;
  std::vector<std::unique_ptr<PrintPhase>> pieces_;
  std::vector<std::unique_ptr<TravelPhase>> travel_;  // travel_[i]: piece i to i + 1
  std::vector<double> lengths_;
  std::size_t piece_ = 0;
  bool travelling_ = false;
};

}  // namespace ppfc::app
