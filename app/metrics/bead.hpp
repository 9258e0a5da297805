#pragma once

// The bead an extruder lays along the printed tool path: its volume per mm of
// path, and how evenly that volume is spread (bead_volume_cv in metrics.json).
//
// The path is the printed tool positions while extruding, in time order; its
// arc length is the distance the nozzle travelled along them. Over each
// control interval the head delivers Q dt, spread evenly over the arc the
// tool covered in it, into bins of `bin` arc length. A tool that stops piles
// its volume into one bin (finite), it never divides by its speed.

#include <vector>

#include "metrics/skin_metrics.hpp"
#include "metrics/trace.hpp"

namespace ppfc::app {

enum class FlowMode {
  constant_flow,       // Q = area * path_speed (constant pressure, the paper's head)
  speed_proportional,  // Q follows area * the measured tool speed through a first-order lag
};

struct ExtruderSettings {
  FlowMode mode = FlowMode::constant_flow;
  double area = 0.0;        // m^2: nominal cross-section (bead width x h_d)
  double path_speed = 0.0;  // m/s: pdot_d
  double response = 0.05;   // s: the lag's time constant (0: none)
  double bin = 1e-3;        // m of arc length per bin
  // m/s: the speed below which a row's volume per mm is taken at this speed
  // (a stopped tool: large but finite)
  double min_speed = 1e-5;
};

// The head's flow, interval by interval while it extrudes (m^3/s): the
// constant flow, or the lag's state following area * the tool's speed (the
// first interval at the flow of its speed). bead_volume and the run's
// deposited surface (run/bead_feed.hpp) take their volumes from it.
class ExtruderFlow {
 public:
  explicit ExtruderFlow(const ExtruderSettings& settings) : e_(settings) {}
  // the flow over an interval of dt (s) in which the tool covered ds (m)
  double step(double dt, double ds);

 private:
  ExtruderSettings e_;
  double flow_ = 0.0;
  bool flowing_ = false;  // the lag has a state
};

struct BeadVolume {
  // per trace row, mm^3 per mm: Q / tool speed over the interval that ends at
  // the row (a segment's first row: the interval after it); NaN when not
  // extruding
  std::vector<double> per_row;
  // mm^3 per mm of each whole bin (the last, partial bin is left out)
  std::vector<double> bins;
  // std / mean over the bins; 0 with fewer than two bins
  double cv = 0.0;
};

BeadVolume bead_volume(const std::vector<TraceRow>& trace, const ExtruderSettings& settings);

// Where the bead landed and how wide it is, as skin_metrics measures it: the
// true nozzle's deposit points with the width the bead's volume per mm
// spreads to at the true gap (conservation of volume: width = (Q / v) /
// gap), at most kWidestBead times the nominal width (m), and none where the
// nozzle is in the skin; each measured against the plan's segment the robot
// was following (its row's k_hat)
inline constexpr double kWidestBead = 3.0;
std::vector<BeadSample> bead_samples(const std::vector<DepositPoint>& deposit,
                                     const std::vector<TraceRow>& trace, double nominal_width);

}  // namespace ppfc::app
