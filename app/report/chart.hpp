#pragma once

// The studies' pictures, drawn by the tool itself: a grid of panels, each a
// MuJoCo 2-D figure (mjvFigure drawn by mjr_figure: its axes, ticks, title
// and legend) with filled bars (mjr_rectangle) and text (mjr_label,
// mjr_overlay), on the OSMesa off-screen context of render/image.hpp,
// written as one PNG.
//
// Each axis runs from tick to tick, its step and decimals chosen from its
// range (report/axis.hpp). MuJoCo's limits hold for each panel: at most
// mjMAXLINE (100) lines, the later ones left out, and mjMAXLINEPNT (1000)
// points a line, a longer one thinned evenly. Its fonts are ASCII.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace ppfc::app {

using Rgb = std::array<float, 3>;

// the colours of the pictures: series take them in turn
const Rgb& series_colour(std::size_t i);
inline constexpr Rgb kBarColour = {0.36f, 0.56f, 0.78f};
inline constexpr Rgb kLimitColour = {0.85f, 0.10f, 0.10f};

// a polyline in data units; named ones appear in the legend
struct Line {
  std::string name;
  Rgb rgb{};
  std::vector<std::array<double, 2>> points;
};

// a filled rectangle in data units (a histogram's or a bar chart's bar)
struct Bar {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  Rgb rgb = kBarColour;
  float alpha = 1;  // below 1: blended over what is drawn before it
};

// a name under the x axis at x, in place of the axis' numbers
struct Category {
  double x = 0;
  std::string name;
};

struct Panel {
  std::string title, xlabel;
  // the data shown: each axis extends it to round ticks (report/axis.hpp's
  // nice_axis; an x axis of categories keeps it as it is)
  std::array<double, 2> x_range{0, 1}, y_range{0, 1};
  std::vector<Bar> bars;             // drawn under the lines
  std::vector<Line> lines;           // over the bars
  std::vector<Category> categories;  // when the x axis holds names
  std::string note;                  // a line or two of text, top left
  bool blank = false;                // a cell of the grid left white
};

struct Chart {
  std::string title;  // above the panels
  int columns = 3;    // panels per row
  int panel_width = 640, panel_height = 420;
  std::vector<Panel> panels;
};

// where a panel's data lies in the picture, as mjr_figure placed it: pixel
// columns from the left, rows from the bottom
struct PanelAxes {
  std::array<int, 2> x_pixels{}, y_pixels{};
  std::array<double, 2> x_data{}, y_data{};
  double pixel_x(double x) const;
  double pixel_y(double y) const;
};

// the picture's size for this chart
std::array<int, 2> chart_size(const Chart& chart);

// draws the chart into png (written atomically); each panel's axes. Throws
// ppfc::Error when OpenGL or the file fails.
std::vector<PanelAxes> write_chart(const Chart& chart, const std::filesystem::path& png);

// bars of a histogram of values over [lo, hi] in `bins` bins, and the
// largest count
std::vector<Bar> histogram_bars(const std::vector<double>& values, double lo, double hi, int bins,
                                int& largest);

// the smallest of 1, 1.2, 1.6, 2, 2.4, 3.2, 4, 6, 8 times a power of ten at
// least v > 0: an axis from 0 to it has round ticks at its quarters
double round_top(double v);

// a range that holds every value with a margin of 5 % (a width of 1 around
// one value, when they are all the same)
std::array<double, 2> padded_range(std::vector<double> values);

}  // namespace ppfc::app
