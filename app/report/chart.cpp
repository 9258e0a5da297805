#include "report/chart.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "ppfc/error.hpp"
#include "render/image.hpp"
#include "report/axis.hpp"
#include "sim/mujoco_handles.hpp"

namespace ppfc::app {

namespace fs = std::filesystem;

namespace {

constexpr int kTitleHeight = 44;  // the strip of the chart's title, pixels
constexpr int kFontScale = mjFONTSCALE_150;
constexpr Rgb kText = {0.1f, 0.1f, 0.1f};
constexpr float kWhite[4] = {1, 1, 1, 1};

// the figure's text fields hold so many bytes
template <std::size_t N>
void copy_text(char (&field)[N], const std::string& text) {
  std::strncpy(field, text.c_str(), N - 1);
  field[N - 1] = '\0';
}

// a line's points into the figure, thinned evenly to mjMAXLINEPNT
void set_line(mjvFigure& f, int n, const Line& line) {
  const std::size_t count = line.points.size();
  const std::size_t kept = std::min<std::size_t>(count, mjMAXLINEPNT);
  for (std::size_t i = 0; i < kept; ++i) {
    const std::size_t from = kept < 2 ? i : i * (count - 1) / (kept - 1);
    f.linedata[n][2 * i] = static_cast<float>(line.points[from][0]);
    f.linedata[n][2 * i + 1] = static_cast<float>(line.points[from][1]);
  }
  f.linepnt[n] = static_cast<int>(kept);
  std::copy(line.rgb.begin(), line.rgb.end(), f.linergb[n]);
  copy_text(f.linename[n], line.name);
}

// the figure of a panel: its axes, title and ticks, and, with lines, its
// lines and legend over a transparent figure (the second pass, over the bars)
void fill_figure(mjvFigure& f, const Panel& p, bool lines) {
  mjv_defaultFigure(&f);
  f.flg_extend = 0;
  f.flg_ticklabel[0] = f.flg_ticklabel[1] = 1;
  // the ranges out to round ticks, each printed with the decimals its step needs
  const Axis x = nice_axis(p.x_range[0], p.x_range[1]), y = nice_axis(p.y_range[0], p.y_range[1]);
  const bool names = !p.categories.empty();
  f.range[0][0] = static_cast<float>(names ? p.x_range[0] : x.lo);
  f.range[0][1] = static_cast<float>(names ? p.x_range[1] : x.hi);
  f.range[1][0] = static_cast<float>(y.lo);
  f.range[1][1] = static_cast<float>(y.hi);
  f.gridsize[0] = names ? 5 : x.ticks;
  f.gridsize[1] = y.ticks;
  f.linewidth = 3;
  f.gridwidth = 1;
  const float grid[3] = {0.82f, 0.82f, 0.82f}, pane[4] = {0.97f, 0.97f, 0.97f, 1};
  std::copy(grid, grid + 3, f.gridrgb);
  std::copy(kWhite, kWhite + 4, f.figurergba);
  std::copy(pane, pane + 4, f.panergba);
  const float legend[4] = {1, 1, 1, 0.85f};
  std::copy(legend, legend + 4, f.legendrgba);
  std::copy(kText.begin(), kText.end(), f.textrgb);
  copy_text(f.xformat, names ? " " : tick_format(x));
  copy_text(f.yformat, tick_format(y));
  copy_text(f.title, p.title);
  copy_text(f.xlabel, p.xlabel);
  if (!lines) return;
  f.figurergba[3] = f.panergba[3] = 0;
  int n = 0;
  for (const Line& line : p.lines) {
    if (n == mjMAXLINE) break;
    set_line(f, n++, line);
    f.flg_legend = f.flg_legend || !line.name.empty();
  }
}

PanelAxes axes_of(const mjvFigure& f) {
  PanelAxes a;
  a.x_pixels = {f.xaxispixel[0], f.xaxispixel[1]};
  a.y_pixels = {f.yaxispixel[0], f.yaxispixel[1]};
  a.x_data = {f.xaxisdata[0], f.xaxisdata[1]};
  a.y_data = {f.yaxisdata[0], f.yaxisdata[1]};
  return a;
}

int text_width(const mjrContext& con, const std::string& text) {
  int w = 0;
  for (unsigned char c : text) w += con.charWidth[c];
  return w;
}

// text cut to fit `width` pixels, ".." where it was cut
std::string fitted(const mjrContext& con, std::string text, int width) {
  if (text_width(con, text) <= width) return text;
  while (!text.empty() && text_width(con, text + "..") > width) text.pop_back();
  return text + "..";
}

void draw_bars(const Panel& p, const PanelAxes& a) {
  for (const Bar& b : p.bars) {
    const auto clip_x = [&](double x) {
      return std::clamp(a.pixel_x(x), double(a.x_pixels[0]), double(a.x_pixels[1] + 1));
    };
    const auto clip_y = [&](double y) {
      return std::clamp(a.pixel_y(y), double(a.y_pixels[0]), double(a.y_pixels[1] + 1));
    };
    const int left = static_cast<int>(std::lround(clip_x(std::min(b.x0, b.x1))));
    const int right = static_cast<int>(std::lround(clip_x(std::max(b.x0, b.x1))));
    const int bottom = static_cast<int>(std::lround(clip_y(std::min(b.y0, b.y1))));
    const int top = static_cast<int>(std::lround(clip_y(std::max(b.y0, b.y1))));
    if (right <= left || top <= bottom) continue;
    mjr_rectangle({left, bottom, right - left, top - bottom}, b.rgb[0], b.rgb[1], b.rgb[2],
                  b.alpha);
  }
}

// the category names in the row the x axis' numbers would take
void draw_categories(const Panel& p, const PanelAxes& a, const mjrContext& con) {
  if (p.categories.empty()) return;
  const int width =
      std::max(8, (a.x_pixels[1] - a.x_pixels[0]) / static_cast<int>(p.categories.size()) - 4);
  const int bottom = a.y_pixels[0] - con.charHeight - con.charHeight / 2;
  for (const Category& c : p.categories) {
    const int centre = static_cast<int>(std::lround(a.pixel_x(c.x)));
    mjr_label({centre - width / 2, bottom, width, con.charHeight}, mjFONT_NORMAL,
              fitted(con, c.name, width).c_str(), 1, 1, 1, 1, kText[0], kText[1], kText[2], &con);
  }
}

// the note's lines at the top left of the pane
void draw_note(const Panel& p, const PanelAxes& a, const mjrContext& con) {
  const int pad = con.charHeight / 4, room = (a.x_pixels[1] - a.x_pixels[0]) * 2 / 3;
  int top = a.y_pixels[1] - pad, start = 0;
  while (start <= static_cast<int>(p.note.size()) && !p.note.empty()) {
    std::size_t end = p.note.find('\n', start);
    if (end == std::string::npos) end = p.note.size();
    const std::string line = fitted(con, p.note.substr(start, end - start), room);
    const int w = text_width(con, line) + 2 * pad;
    top -= con.charHeight;
    mjr_label({a.x_pixels[0] + pad, top, w, con.charHeight}, mjFONT_NORMAL, line.c_str(), 1.0f,
              0.97f, 0.80f, 1, kText[0], kText[1], kText[2], &con);
    start = static_cast<int>(end) + 1;
  }
}

// one panel in its viewport: the figure, the bars, the figure's lines over them
PanelAxes draw_panel(const Panel& p, const mjrRect& viewport, const mjrContext& con) {
  auto figure = std::make_unique<mjvFigure>();
  fill_figure(*figure, p, false);
  mjr_figure(viewport, figure.get(), &con);
  const PanelAxes axes = axes_of(*figure);
  draw_bars(p, axes);
  fill_figure(*figure, p, true);
  mjr_figure(viewport, figure.get(), &con);
  draw_categories(p, axes, con);
  if (!p.note.empty()) draw_note(p, axes, con);
  return axes;
}

std::string offscreen_model(int w, int h) {
  return "<mujoco><visual><global offwidth=\"" + std::to_string(w) + "\" offheight=\"" +
         std::to_string(h) + "\"/></visual></mujoco>";
}

}  // namespace

const Rgb& series_colour(std::size_t i) {
  static const Rgb colours[] = {{0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.17f, 0.63f, 0.17f},
                                {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                                {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f}, {0.74f, 0.74f, 0.13f},
                                {0.09f, 0.75f, 0.81f}};
  return colours[i % (sizeof colours / sizeof colours[0])];
}

double PanelAxes::pixel_x(double x) const {
  // mjr_figure pads the data range by 0.001 of its width on each side
  const double pad = 0.001 * (x_data[1] - x_data[0]);
  return x_pixels[0] + (x - (x_data[0] - pad)) / (x_data[1] - x_data[0] + 2 * pad) *
                           (x_pixels[1] - x_pixels[0] + 1);
}

double PanelAxes::pixel_y(double y) const {
  const double pad = 0.001 * (y_data[1] - y_data[0]);
  return y_pixels[0] + (y - (y_data[0] - pad)) / (y_data[1] - y_data[0] + 2 * pad) *
                           (y_pixels[1] - y_pixels[0] + 1);
}

std::array<int, 2> chart_size(const Chart& c) {
  const int columns =
      std::max(1, std::min<int>(c.columns, std::max<std::size_t>(1, c.panels.size())));
  const int rows = std::max<int>(1, (static_cast<int>(c.panels.size()) + columns - 1) / columns);
  return {columns * c.panel_width, rows * c.panel_height + (c.title.empty() ? 0 : kTitleHeight)};
}

std::vector<PanelAxes> write_chart(const Chart& c, const fs::path& png) {
  const auto [w, h] = chart_size(c);
  const int columns = w / c.panel_width;
  OsMesa gl(w, h);
  const ModelPtr model = load_model_from_string(offscreen_model(w, h), "chart.xml");
  ContextPtr con = make_default_context();
  mjr_makeContext(model.get(), con.get(), kFontScale);
  mjr_setBuffer(mjFB_OFFSCREEN, con.get());
  if (con->currentBuffer != mjFB_OFFSCREEN) {
    throw Error("MuJoCo: the offscreen buffer is not available in this OpenGL context");
  }
  mjr_rectangle({0, 0, w, h}, 1, 1, 1, 1);
  if (!c.title.empty()) {
    mjr_label({0, h - kTitleHeight, w, kTitleHeight}, mjFONT_NORMAL, c.title.c_str(), 1, 1, 1, 1,
              kText[0], kText[1], kText[2], con.get());
  }
  std::vector<PanelAxes> axes;
  for (std::size_t i = 0; i < c.panels.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const int top = h - (c.title.empty() ? 0 : kTitleHeight) - row * c.panel_height;
    const mjrRect viewport{col * c.panel_width, top - c.panel_height, c.panel_width,
                           c.panel_height};
    axes.push_back(c.panels[i].blank ? PanelAxes{} : draw_panel(c.panels[i], viewport, *con));
  }
  std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * h * 3);
  mjr_readPixels(rgb.data(), nullptr, {0, 0, w, h}, con.get());
  write_png(png, rgb, w, h);
  return axes;
}

std::vector<Bar> histogram_bars(const std::vector<double>& values, double lo, double hi, int bins,
                                int& largest) {
  std::vector<int> counts(std::max(1, bins), 0);
  const double width = (hi - lo) / counts.size();
  for (double v : values) {
    const int i = static_cast<int>(std::floor((v - lo) / width));
    ++counts[std::clamp(i, 0, static_cast<int>(counts.size()) - 1)];
  }
  std::vector<Bar> bars;
  largest = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    largest = std::max(largest, counts[i]);
    if (counts[i] > 0) bars.push_back({lo + i * width, lo + (i + 1) * width, 0.0, 1.0 * counts[i]});
  }
  return bars;
}

double round_top(double v) {
  if (!(v > 0)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.2, 1.6, 2.0, 2.4, 3.2, 4.0, 6.0, 8.0}) {
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  }
  return 10 * decade;
}

std::array<double, 2> padded_range(std::vector<double> values) {
  if (values.empty()) return {0, 1};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*hi - *lo <= 1e-12 * std::max(1.0, std::abs(*lo))) return {*lo - 0.5, *hi + 0.5};
  const double margin = 0.05 * (*hi - *lo);
  return {*lo - margin, *hi + margin};
}

}  // namespace ppfc::app
