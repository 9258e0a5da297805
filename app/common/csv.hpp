#pragma once

// CSV lines as the testbed writes them (trials.csv, compare.csv): cells
// joined by commas, a cell with a comma, quote or line break quoted (quotes
// doubled, line breaks made spaces); and read back.

#include <string>
#include <vector>

namespace ppfc::app {

// one CSV line (no newline), cells quoted where they need it
std::string csv_row(const std::vector<std::string>& cells);

// the cells of one line (no newline) as csv_row writes them; false when the
// line ends inside quotes (a row cut short)
bool csv_cells(const std::string& line, std::vector<std::string>& cells);

}  // namespace ppfc::app
