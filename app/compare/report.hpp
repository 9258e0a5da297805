#pragma once

// compare.csv and compare.md from the runs of ppfc-sim compare.

#include <string>
#include <vector>

#include "compare/rows.hpp"

namespace ppfc::app {

// the Markdown table, one row per scenario and controller in the order they
// first appear in rows, then one line per scenario naming the best
// controller on tracking rms, angle rms and layer height. The skin-frame
// columns (bead placement, on target, true gap) appear when a row has them.
std::string compare_markdown(const std::vector<RunRow>& rows);

}  // namespace ppfc::app
