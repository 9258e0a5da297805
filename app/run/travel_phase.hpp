#pragma once

// The move between two pieces of a print (run/print_sequence.hpp), the
// extruder off: the nozzle lifts by path.travel_clearance_mm along the
// normal at the end of one piece, moves over the skin at that clearance to
// the line over the start of the next, and comes down to h_d there. Each
// stage is the approach controller (ppfc/approach_controller.hpp) on a line
// along a path normal, with the layer-height law holding the gap it asks
// for: the clearance over h_d while lifting and moving (the rangefinder
// reads the skin under the nozzle all the way, so the nozzle follows the
// skin's shape at the clearance), h_d while lowering. The lowering ends as
// the run's first approach does: the gap within 0.05 mm of h_d, the tool on
// the line and its axis along the piece's first normal, for 20 readings.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "metrics/trace.hpp"
#include "ppfc/approach_controller.hpp"
#include "ppfc/path.hpp"

namespace ppfc::app {

struct RunConfig;

class TravelPhase {
 public:
  // from the last point of `from` to the first of `to` (base frame)
  TravelPhase(const RobotModel& model, const RunConfig& c, const Path& from, const Path& to);

  // the command for this control step; fills the row (travel, not extruding)
  const Eigen::VectorXd& step(const Eigen::Ref<const Eigen::VectorXd>& q,
                              const SensorReading& reading, TraceRow& row);
  // after step: the nozzle is down on the next piece's start
  bool arrived() const { return stage_ == Stage::arrived; }
  // after step: the nozzle has lifted off the piece it left
  bool lifted() const { return stage_ != Stage::lift; }
  // a stage took longer than it can (the run's outcome is then approach_failed)
  bool timed_out(double t) const;

 private:
  enum class Stage { lift, move, lower, arrived };
  void advance(const ApproachResult& a, const SensorReading& reading, double t);

  const double target_, travel_gap_;
  ApproachController lift_, move_, lower_;
  Stage stage_ = Stage::lift;
  int still_ = 0;              // consecutive readings that hold the stage's end
  double stage_start_ = -1.0;  // s, when the stage began (-1: not yet)
};

}  // namespace ppfc::app
