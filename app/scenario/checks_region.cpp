// The checks of the print region, its infill and G-code (app/toolpath; the
// other checks between keys: checks.cpp).

#include <string>

#include "scenario/blame.hpp"

namespace ppfc::app::detail {

namespace {

// layers print a region's plan: an outline or a wound (flush: the wound)
void check_layers(const Blame& blame, const Scenario& s) {
  const LayersSection& l = s.layers;
  if (l.count == 1 && l.fill == LayerFill::none) return;
  const std::string region = find_key("path.region")->write(s);
  if (l.fill == LayerFill::flush && s.path.region != RegionKind::wound) {
    blame.fail_found(blame.pick({"layers.fill", "path.region"}),
                     "path.region wound with layers.fill flush (the wound's volume is sliced)",
                     "path.region " + region);
  }
  if (s.path.region == RegionKind::square || s.path.source == PathSource::gcode) {
    blame.fail_found(
        blame.pick({"layers.count", "path.region", "path.source"}),
        "path.region wound or outline with more than one layer (a region's plan "
        "is printed layer on layer)",
        "path.region " + region + " and path.source " + find_key("path.source")->write(s));
  }
  if (l.rescan) {
    blame.fail_found("layers.rescan", "false (a rescan between layers is not built yet)", "true");
  }
}

}  // namespace

void check_region(const Blame& blame, const Scenario& s) {
  const PathSection& p = s.path;
  if (p.source == PathSource::gcode) {
    if (p.region != RegionKind::square) {
      blame.fail_found(
          blame.pick({"path.region", "path.source"}),
          "path.region square with path.source gcode (the G-code is the path)",
          "path.region " + find_key("path.region")->write(s) + " and path.source gcode");
    }
    if (p.gcode_file.empty()) {
      blame.fail_found("path.gcode_file", "a G-code file since path.source is gcode", "nothing",
                       "path.source");
    }
    require_file(blame, "path.gcode_file", p.gcode_file, "G-code file");
  }
  if (!p.gcode_origin_mm.empty() && p.gcode_origin_mm.size() != 2) {
    blame.fail("path.gcode_origin_mm", "2 numbers (x, y), or [] for path.centre_mm");
  }
  if (p.region == RegionKind::outline) {
    if (p.outline_file.empty()) {
      blame.fail_found("path.outline_file", "a CSV file of x_mm,y_mm since path.region is outline",
                       "nothing", "path.region");
    }
    require_file(blame, "path.outline_file", p.outline_file, "outline CSV file");
  }
  check_layers(blame, s);
  if (p.region == RegionKind::square && p.source == PathSource::pattern) return;
  require_order(blame, "path.point_spacing_mm", p.point_spacing_mm, "path.line_spacing_mm",
                p.line_spacing_mm, true, " (the points of an infill's lines)");
  // the rangefinder reads the gap while the nozzle travels at the clearance
  const double travel_gap = s.layer_height.target_mm + p.travel_clearance_mm;
  if (travel_gap >= s.rangefinder.max_range_mm) {
    blame.fail(blame.pick({"path.travel_clearance_mm", "rangefinder.max_range_mm"}),
               "a travel gap (layer_height.target_mm + path.travel_clearance_mm, " +
                   num(travel_gap) + " mm) within rangefinder.max_range_mm (" +
                   num(s.rangefinder.max_range_mm) + " mm)");
  }
}

}  // namespace ppfc::app::detail
