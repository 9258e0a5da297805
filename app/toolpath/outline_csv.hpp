#pragma once

// A clinician's outline of the print region: a CSV file of the polygon's
// corners in the skin frame's x-y plane, millimetres, as drawn on the scan.
//
//   x_mm,y_mm            one closed polygon, a corner a line
//   loop,x_mm,y_mm       several: loop 0 the outer edge, 1, 2, ... holes,
//                        each loop's lines together, loops in order
//
// Either orientation; the first corner may be repeated at the end. Blank
// lines and lines starting with '#' are skipped. The region goes onto the
// skin where it is used (SkinChart: down the skin frame's z).

#include <filesystem>

#include "toolpath/region.hpp"

namespace ppfc::app {

// Throws ScenarioError naming the file, line and column, what was expected
// and what was found (a missing or unknown header, a cell that is not a
// finite number, a loop out of order, a loop of fewer than 3 corners), or
// ppfc::Error when the file cannot be read or the loops leave no region.
PrintRegion read_outline_csv(const std::filesystem::path& file);

}  // namespace ppfc::app
