#include "run/region_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "ppfc/error.hpp"
#include "run/layer_plan.hpp"
#include "toolpath/gcode_place.hpp"
#include "toolpath/outline_csv.hpp"
#include "toolpath/wound_finder.hpp"

namespace ppfc::app {
namespace {

constexpr double kMm = 1e-3;
constexpr double kEdgeSpacing = 0.1e-3;  // m, the region's edge sampled for its measures

Eigen::Vector2d centre(const PathSection& p) {
  return {p.centre_mm[0] * kMm, p.centre_mm[1] * kMm};
}

// the search on the exact skin; on a scan (scanned), with the scan's grid and smoothing
WoundSearch wound_search(const PathSection& p, bool scanned = false) {
  WoundSearch w;
  w.centre = centre(p);
  w.threshold = p.wound_threshold_mm * kMm;
  if (scanned) {
    w.grid_spacing = p.wound_grid_mm * kMm;
    w.smoothing = p.wound_smoothing_mm * kMm;
  }
  return w;
}

InfillSettings infill_settings(const Scenario& s) {
  const PathSection& p = s.path;
  InfillSettings i;
  i.pattern = p.infill == InfillKind::zigzag    ? InfillPattern::zigzag
              : p.infill == InfillKind::contour ? InfillPattern::contour
                                                : InfillPattern::contour_zigzag;
  i.perimeters = p.perimeters;
  i.angle = p.infill_angle_deg * M_PI / 180.0;
  i.line_spacing = p.line_spacing_mm * kMm;
  i.bead_width = s.extruder.bead_width_mm * kMm;
  i.turn_radius = 0.5 * i.line_spacing;  // a U-turn between neighbouring lines
  i.min_piece_length = p.min_piece_length_mm * kMm;
  i.point_spacing = p.point_spacing_mm * kMm;
  i.travel_clearance = p.travel_clearance_mm * kMm;
  return i;
}

GcodePlacement gcode_placement(const PathSection& p) {
  GcodePlacement g;
  g.origin = p.gcode_origin_mm.size() == 2
                 ? Eigen::Vector2d(p.gcode_origin_mm[0] * kMm, p.gcode_origin_mm[1] * kMm)
                 : centre(p);
  g.use_feed_rate = p.gcode_feed_rate;
  g.point_spacing = p.point_spacing_mm * kMm;
  g.travel_clearance = p.travel_clearance_mm * kMm;
  return g;
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", metres / kMm);
  return text;
}

std::vector<std::string> gcode_notes(const GcodeProgram& g, const Toolpath& path) {
  std::ostringstream moves, skipped;
  moves << "G-code " << g.file << ": " << g.moves.size() - g.preamble_moves
        << " moves of its layer, " << path.pieces.size() << " extruding piece(s), "
        << g.preamble_moves << " move(s) of the preamble not printed";
  skipped << "G-code " << g.file << ": " << g.skipped_total()
          << " machine command(s) skipped (no meaning on skin):";
  for (const auto& [code, count] : g.skipped) skipped << " " << code << " x" << count;
  return {moves.str(), skipped.str()};
}

std::vector<std::string> short_piece_notes(const Toolpath& path) {
  std::vector<std::string> out;
  for (const ShortPiece& p : path.short_pieces) {
    out.push_back("infill: a piece of " + mm(p.length) + " (below path.min_piece_length_mm) " +
                  (p.merged ? "merged into piece " + std::to_string(p.into) : "dropped"));
  }
  return out;
}

// the region found or drawn, on the chart
PrintRegion region_on(const Scenario& s, const SkinChart& chart) {
  if (s.path.region == RegionKind::outline) return read_outline_csv(s.path.outline_file);
  return find_wound(chart, wound_search(s.path)).region;
}

// each piece in the base frame, with its speed and its place in World::path
void place_pieces(const Scenario& s, const Eigen::Isometry3d& frame, RegionPlan& out) {
  int first = 0;
  for (const ToolpathPiece& piece : out.toolpath.pieces) {
    const Eigen::Matrix3Xd points = frame * piece.points;
    const Eigen::Matrix3Xd normals = -(frame.linear() * piece.normals);
    out.paths.emplace_back(points, normals);
    double speed = s.path.speed_mm_s;
    if (!piece.speed.empty()) {
      double sum = 0.0;
      for (double v : piece.speed) sum += v;
      speed = sum / static_cast<double>(piece.speed.size()) / kMm;
    }
    out.speeds.push_back(speed);
    out.first_point.push_back(first);
    first += static_cast<int>(piece.points.cols());
  }
}

}  // namespace

int RegionPlan::piece_of_segment(int k) const {
  const auto it = std::upper_bound(first_point.begin(), first_point.end(), k);
  return std::max(0, static_cast<int>(it - first_point.begin()) - 1);
}

bool RegionPlan::is_link(int k) const {
  return std::find(first_point.begin(), first_point.end(), k + 1) != first_point.end() && k >= 0;
}

bool prints_pieces(const Scenario& s) {
  return s.path.region != RegionKind::square || s.path.source == PathSource::gcode;
}

RegionPlan plan_region(const Scenario& s, const SurfaceQuery& seen,
                       const Eigen::Isometry3d& seen_frame, const SurfaceQuery& exact,
                       const Eigen::Isometry3d& exact_frame) {
  const SkinChart chart(seen, seen_frame);
  RegionPlan out;
  if (s.path.source == PathSource::gcode) {
    const GcodeProgram program = read_gcode(s.path.gcode_file);
    out.toolpath = place_gcode(program, chart, gcode_placement(s.path));
    out.notes = gcode_notes(program, out.toolpath);
    out.line_spacing = s.extruder.bead_width_mm * kMm;  // for the area it covers
  } else {
    std::optional<FoundWound> wound;
    if (s.path.region == RegionKind::wound)
      wound = find_wound(chart, wound_search(s.path, s.scan.enabled));
    out.region = wound ? wound->region : read_outline_csv(s.path.outline_file);
    if (s.path.region == RegionKind::wound) {
      out.exact_region = region_on(s, SkinChart(exact, exact_frame));
      out.edge_rms = edge_rms_distance(*out.region, *out.exact_region, kEdgeSpacing);
    }
    out.measure = measure_region(*out.region, chart, kEdgeSpacing);
    const InfillSettings settings = infill_settings(s);
    InfillPlan infill = plan_infill(*out.region, chart, settings);
    out.toolpath = std::move(infill.path);
    out.levels = std::move(infill.levels);
    out.line_spacing = s.path.line_spacing_mm * kMm;
    out.notes = short_piece_notes(out.toolpath);
    if (s.layers.fill == LayerFill::flush) {
      flush_layers(s, chart, settings, *wound, out);
    } else {
      repeat_layers(s, chart, settings, out);
    }
  }
  if (out.toolpath.pieces.empty()) throw Error(s.source_file + ": the plan has no piece to print");
  place_pieces(s, seen_frame, out);
  return out;
}

PlannedPath joined_path(const RegionPlan& plan) {
  int n = 0;
  for (const Path& p : plan.paths) n += p.size();
  PlannedPath out;
  out.points.resize(3, n);
  out.normals.resize(3, n);
  int at = 0;
  for (const Path& p : plan.paths) {
    out.points.middleCols(at, p.size()) = p.points();
    out.normals.middleCols(at, p.size()) = p.normals();
    at += p.size();
  }
  out.arc_length.assign(static_cast<std::size_t>(n), 0.0);
  for (int k = 1; k < n; ++k) {
    out.arc_length[k] = out.arc_length[k - 1] + (out.points.col(k) - out.points.col(k - 1)).norm();
  }
  out.max_normal_variation_deg = max_angle_between_deg(out.normals);
  out.area_mm2 = plan.region ? plan.measure.area * 1e6
                             : plan.toolpath.extruding_length() * plan.line_spacing * 1e6;
  return out;
}

}  // namespace ppfc::app
