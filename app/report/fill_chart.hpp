#pragma once

// The picture of a wound filled in layers (fill.png, from a run folder's
// fill.csv and fill_section.csv): the final fill's error over the wound as
// a map, coloured from under (blue) through flush (white) to proud (red),
// with a scale strip beside it and the section's place drawn across it;
// the section through the wound's centre with the skin, the intact skin
// and the top after every layer; and the error along that section with the
// +-0.15 mm band the fill_within_fraction metric counts.

#include <filesystem>
#include <string>

#include "folder/run_folder.hpp"
#include "report/chart.hpp"

namespace ppfc::app {

inline constexpr double kFillColourRange = 0.3e-3;  // m: the map's colours saturate beyond +-this
inline constexpr double kFillMapCell = 0.25e-3;     // m: the map's cells (the mean of their nodes)

// the chart of a fill; title: a line above it
Chart fill_chart(const FillMap& fill, const std::string& title);

// the error's colour: blue at -kFillColourRange, white at 0, red at +kFillColourRange
Rgb fill_colour(double error);

// fill.png into the run folder when it holds fill.csv; its path, or "" when
// the run filled no wound. Throws ppfc::Error naming a bad file.
std::string write_fill_picture(const std::filesystem::path& run_dir);

}  // namespace ppfc::app
