#pragma once

// A region's print in layers (layers.*; run/region_plan.hpp): the pieces of
// every layer, one layer after the other, each piece's layer in its
// ToolpathPiece::layer (0 first), the travel between them planned again.
//
// - fill none: the region's plan printed layers.count times, layer k's
//   pieces lifted by k layer heights along the skin's normal.
// - fill flush: the wound's depth below the wound finder's fit of the
//   intact skin (FoundWound::depth, on the search's grid) sliced from that
//   fit downwards (deposit/layers.hpp): a node gets the nearest whole
//   number of layers to its depth. Each layer prints where the wound is
//   still deeper than half a layer: layer j (0 first) where it is deeper
//   than (j + 1/2) layers, so the first is the widest and a bowl gets more
//   layers at its centre than at its edge. (The slicing's own order, the
//   deepest first, ends in the same fill, but each layer would then cross
//   the edge of the smaller one under it, a step up one layer high at a gap
//   of one layer: the nozzle runs into it.) A layer's region is the zero
//   contour of that field around the part that holds the wound's centre
//   (else the largest), filled with the scenario's infill on the skin. Its
//   points stay on the skin: the height over the layer below is the
//   layer-height law's (22) from the rangefinder; every layer before it
//   holds its region, so j layers are planned under it.
//
// Either way the planner assumes each layer as planned (layers.rescan
// false): the achievable tool path adds the bead planned under each point
// (RegionPlan::planned_bead), the skin's normals kept.

#include "run/region_plan.hpp"
#include "toolpath/wound_finder.hpp"

namespace ppfc::app {

// layers.fill none with more than one layer: out's toolpath repeated
void repeat_layers(const Scenario& s, const SkinChart& chart, const InfillSettings& infill,
                   RegionPlan& out);

// layers.fill flush: out's toolpath and levels replaced by the wound's
// layers. Throws ppfc::Error when no layer has a region.
void flush_layers(const Scenario& s, const SkinChart& chart, const InfillSettings& infill,
                  const FoundWound& wound, RegionPlan& out);

// each layer's thickness (m): layers.height_mm, else layer_height.target_mm
double layer_thickness(const Scenario& s);

}  // namespace ppfc::app
