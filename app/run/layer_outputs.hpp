#pragma once

// After a print in layers (layers.*): how flush the wound ended, against the
// intact skin (the generated forearm without its wound, at the skin's rest
// place), over the wound (where the intact skin lies more than
// kWoundEdge above the skin), the fill_* metrics (deposit/fill_error.hpp);
// and each layer's row of layers.csv: the thickness it added over its
// region against its target, its coverage (deposit/fill_error.hpp's
// layer_outcome), and how its pieces were tracked (each extruding row's
// tool position against its piece's achievable path).

#include <optional>
#include <vector>

#include "folder/run_folder.hpp"
#include "metrics/metrics.hpp"
#include "metrics/trace.hpp"
#include "run/bead_feed.hpp"

namespace ppfc::app {

struct World;

inline constexpr double kWoundEdge = 0.05e-3;  // m: the wound's area starts this deep

struct LayerOutputs {
  std::vector<LayerRow> rows;   // layers.csv
  std::optional<FillMap> fill;  // fill.csv and fill_section.csv: a wound on a generated skin
};

// the fill_* metrics into m (a wound on a generated skin; else left at 0),
// the map of the fill's error, and the layers' rows
LayerOutputs layer_outputs(const World& w, const BeadFeed& bead, const std::vector<TraceRow>& trace,
                           RunMetrics& m);

}  // namespace ppfc::app
