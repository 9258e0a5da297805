#pragma once

// The bead of a print in layers as part of the world (app/deposit,
// layers.*): the deposited surface over the print region in the true skin's
// frame at rest, fed at each control step by the true nozzle (its tip and
// axis at the skin's rest place) with the volume the head delivered over
// the step (metrics/bead.hpp's ExtruderFlow, the flow bead_volume measures).
// The rangefinder, the true gap and the nozzle's contacts see skin plus its
// layer_below top (run/robot.hpp, run/runner.cpp). Built before the loop;
// a step allocates nothing.

#include <Eigen/Core>
#include <vector>

#include "deposit/deposited_surface.hpp"
#include "metrics/bead.hpp"
#include "metrics/trace.hpp"
#include "run/truth.hpp"

namespace ppfc::app {

struct World;

class BeadFeed {
 public:
  // the surface over the plan's pieces (World::region), kMargin around them
  explicit BeadFeed(const World& w);
  static constexpr double kMargin = 4e-3;  // m: beyond the pieces (a calibration error's reach)

  const DepositedSurface& surface() const { return surface_; }
  // a recorded row: while it extrudes, the step's volume laid along the
  // nozzle's path; the extruder's start and stop begin and end a stroke
  void step(const TraceRow& row, const NozzleTruth& nozzle);
  // layer `layer` (0 first) begins: what was laid is the surface it is laid on
  void begin_layer(int layer);
  int layer() const { return layer_; }
  // the extruder stops for good (the loop's end)
  void finish();
  // m^3 the head delivered while printing
  double delivered() const { return delivered_; }
  // the top (Top::current's node heights) as layer `layer` (0 first) began
  const std::vector<double>& top_before(int layer) const {
    return tops_before_[static_cast<std::size_t>(layer)];
  }

 private:
  DepositedSurface surface_;
  ExtruderFlow flow_;
  bool in_stroke_ = false;
  double t_ = 0.0;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();  // the last extruding row's tool position
  double delivered_ = 0.0;
  int layer_ = 0;
  std::vector<std::vector<double>> tops_before_;  // per layer, sized before the loop
};

}  // namespace ppfc::app
