#pragma once

// The floor of a wound's fill (layers.*): the top a perfect controller
// would leave. The same deposited surface (deposit/deposited_surface.hpp)
// is fed along the achievable tool path (World::achievable_tool_path: each
// planned point carried along its normal onto the skin the robot sees and
// lifted by h_d and the layers planned under it), taken back to the true
// skin through the robot's own view (World::robot_view), piece by piece and
// layer by layer, each piece at its speed and the head's flow
// (metrics/bead.hpp's ExtruderFlow), the nozzle's axis along the planned
// normal. What the fill metrics then measure of that top is the plan's own
// error, which no controller can change: the wound finder's fit of the
// intact skin, the rounding to whole layers, the calibration error's shift
// across the skin (the layers' edges moved against the wound's own), and
// the bead's own shape at the edges.

#include <vector>

#include "deposit/deposited_surface.hpp"

namespace ppfc::app {

struct World;

// the perfect controller's top (local z per node) on a surface over the
// same grid and skin as `surface`; w.region must be a print in pieces
std::vector<double> perfect_fill_top(const World& w, const DepositedSurface& surface);

}  // namespace ppfc::app
