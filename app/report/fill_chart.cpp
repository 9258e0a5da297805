#include "report/fill_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace ppfc::app {

namespace {

constexpr double kMm = 1e3;
constexpr double kBand = 0.15;  // mm: fill_within_fraction's band
constexpr Rgb kBlack = {0.1f, 0.1f, 0.1f};
constexpr Rgb kGrey = {0.55f, 0.55f, 0.55f};

std::string format(const char* f, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, f, a, b);
  return text;
}

// half the side of a square of round ticks (quarters, mjvFigure's grid)
// around the origin that holds every node and `room` mm beside them
double half_side(const FillMap& f, double room) {
  double most = 0.0;
  for (const FillNode& n : f.nodes) most = std::max({most, std::abs(n.x), std::abs(n.y)});
  return 4.0 * std::ceil((most * kMm + room) / 4.0);
}

// the map's cells: each the mean error of its nodes in the wound
Panel map_panel(const FillMap& f) {
  std::map<std::pair<long, long>, std::pair<double, int>> cells;
  for (const FillNode& n : f.nodes) {
    if (!std::isfinite(n.error)) continue;
    auto& c = cells[{std::lround(std::floor(n.x / kFillMapCell)),
                     std::lround(std::floor(n.y / kFillMapCell))}];
    c.first += n.error;
    ++c.second;
  }
  Panel p;
  p.title = "fill error: final top less intact skin";
  p.xlabel = "x along the forearm, mm (y across it)";
  for (const auto& [key, c] : cells) {
    const double x = key.first * kFillMapCell * kMm, y = key.second * kFillMapCell * kMm;
    p.bars.push_back(
        {x, x + kFillMapCell * kMm, y, y + kFillMapCell * kMm, fill_colour(c.first / c.second)});
  }
  // the scale: a strip at the right, bottom to top the colours' range
  const double l = half_side(f, 2.0);
  const int steps = 60;
  for (int i = 0; i < steps; ++i) {
    const double v = -kFillColourRange + 2.0 * kFillColourRange * (i + 0.5) / steps;
    const double y = -l + 2.0 * l * i / steps;
    p.bars.push_back({l - 1.5, l - 0.5, y, y + 2.0 * l / steps, fill_colour(v)});
  }
  p.lines.push_back({"", kBlack, {{-l, f.section.y * kMm}, {l - 2.0, f.section.y * kMm}}});
  p.x_range = {-l, l};
  p.y_range = {-l, l};
  p.note = format("scale at right: %.1f mm blue,", -kFillColourRange * kMm) +
           format("\n0 white, +%.1f mm red;", kFillColourRange * kMm) + "\nblack line: the section";
  return p;
}

// the heights along the section over the intact skin there (its depth below
// it for the skin), so that the intact skin is the line at 0
Panel section_panel(const FillSection& s, double l) {
  const auto line = [&](const std::string& name, const Rgb& rgb, const std::vector<double>& z) {
    Line out{name, rgb, {}};
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double v = (z[i] - s.intact[i]) * kMm;
      if (std::isfinite(v)) out.points.push_back({s.x[i] * kMm, v});
    }
    return out;
  };
  Panel p;
  p.title = format("section through the wound's centre (y = %.1f mm)", s.y * kMm);
  p.xlabel = "x, mm (height over the intact skin, mm)";
  p.lines.push_back(line("skin", kBlack, s.skin));
  for (std::size_t k = 0; k < s.tops.size(); ++k) {
    p.lines.push_back(line("layer " + std::to_string(k + 1), series_colour(k), s.tops[k]));
  }
  p.lines.push_back(line("intact skin", kGrey, s.intact));
  double low = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double v = (s.skin[i] - s.intact[i]) * kMm;
    if (std::isfinite(v)) low = std::min(low, v);
  }
  // quarters of 0.6 mm: ticks at -1.6, -1.0, ... 0.8 for a 1 mm wound
  const double bottom = 0.8 - 2.4 * std::ceil((0.8 - low) / 2.4);
  p.x_range = {-l, l};
  p.y_range = {bottom, 0.8};
  return p;
}

// the final top's error along the section, with the band
Panel section_error_panel(const FillSection& s, double l) {
  Panel p;
  p.title = "error along the section: final top less intact skin";
  p.xlabel = "x, mm (error, mm)";
  Line e{"error", series_colour(0), {}};
  const std::vector<double>& last = s.tops.back();
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double v = (last[i] - s.intact[i]) * kMm;
    if (std::isfinite(v)) e.points.push_back({s.x[i] * kMm, v});
  }
  p.lines.push_back(e);
  p.lines.push_back({format("+-%.2f mm", kBand), kLimitColour, {{-l, kBand}, {l, kBand}}});
  p.lines.push_back({"", kLimitColour, {{-l, -kBand}, {l, -kBand}}});
  p.x_range = {-l, l};
  p.y_range = {-0.4, 0.4};
  return p;
}

}  // namespace

Rgb fill_colour(double error) {
  const double t = std::clamp(error / kFillColourRange, -1.0, 1.0);
  constexpr Rgb kBlue = {0.23f, 0.30f, 0.75f}, kRed = {0.71f, 0.02f, 0.15f};
  const Rgb& end = t < 0 ? kBlue : kRed;
  const float a = static_cast<float>(std::abs(t));
  return {1.0f + a * (end[0] - 1.0f), 1.0f + a * (end[1] - 1.0f), 1.0f + a * (end[2] - 1.0f)};
}

Chart fill_chart(const FillMap& fill, const std::string& title) {
  Chart c;
  c.title = title;
  c.columns = 3;
  c.panel_width = 640;
  c.panel_height = 560;
  c.panels.push_back(map_panel(fill));
  if (!fill.section.x.empty() && !fill.section.tops.empty()) {
    const double l = half_side(fill, 2.0);
    c.panels.push_back(section_panel(fill.section, l));
    c.panels.push_back(section_error_panel(fill.section, l));
  }
  return c;
}

std::string write_fill_picture(const std::filesystem::path& run_dir) {
  const std::optional<FillMap> fill = load_fill(run_dir);
  if (!fill || fill->nodes.empty()) return "";
  const RunMetrics m = load_metrics(run_dir);
  const std::filesystem::path png = run_dir / "fill.png";
  char text[240];
  std::snprintf(text, sizeof text,
                "%s: fill rms %.3f mm (floor %.3f), within +-0.15 mm %.1f %% (floor %.1f %%), "
                "volume ratio %.3f, %d layers",
                m.scenario.c_str(), m.fill_rms_error_mm, m.fill_rms_floor_mm,
                100.0 * m.fill_within_fraction, 100.0 * m.fill_within_floor, m.fill_volume_ratio,
                m.layers_printed);
  write_chart(fill_chart(*fill, text), png);
  return png.string();
}

}  // namespace ppfc::app
