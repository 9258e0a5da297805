// The path section's keys of the print region, its infill, its pieces and
// G-code (app/toolpath): one line each, as in schema.cpp.

#include "scenario/schema.hpp"

namespace ppfc::app::detail {

std::vector<Key> region_keys() {
  using S = Scenario;
  using PS = PathSection;
  Key origin =
      numbers_or_none("path.gcode_origin_mm", field(&S::path, &PS::gcode_origin_mm), any_number(),
                      "mm", "where the G-code's X0 Y0 lies in the skin frame's x-y");
  origin.type = "list of 2 numbers, or [] for path.centre_mm";
  return {
      choice("path.region", field(&S::path, &PS::region),
             {{"square", RegionKind::square},
              {"wound", RegionKind::wound},
              {"outline", RegionKind::outline}},
             "what is printed: path.pattern over a square of path.area_mm2, the wound found on "
             "the skin the planner sees, or the polygon of path.outline_file"),
      real("path.wound_threshold_mm", field(&S::path, &PS::wound_threshold_mm), positive(), "mm",
           "the wound: skin deeper than this below a smooth fit of the skin around it"),
      real("path.wound_grid_mm", field(&S::path, &PS::wound_grid_mm), positive(), "mm",
           "on a scan: the wound finder's grid (never finer than the scan's facets)"),
      real("path.wound_smoothing_mm", field(&S::path, &PS::wound_smoothing_mm), non_negative(),
           "mm",
           "on a scan: the heights smoothed over this length before the wound's fit (0: none)"),
      file_name("path.outline_file", field(&S::path, &PS::outline_file),
                "the outline: CSV of x_mm,y_mm corners in the skin frame's x-y"),
      choice("path.infill", field(&S::path, &PS::infill),
             {{"zigzag", InfillKind::zigzag},
              {"contour", InfillKind::contour},
              {"contour_zigzag", InfillKind::contour_zigzag}},
             "how a region is filled: zigzag lines, loops parallel to its edge, or "
             "path.perimeters loops then a zigzag"),
      integer("path.perimeters", field(&S::path, &PS::perimeters), IntBound{1, 1000},
              "contour_zigzag: loops along the edge before the zigzag"),
      real("path.infill_angle_deg", field(&S::path, &PS::infill_angle_deg), within(-360, 360),
           "deg", "the zigzag's lines from the skin frame's x axis"),
      choice("path.source", field(&S::path, &PS::source),
             {{"pattern", PathSource::pattern}, {"gcode", PathSource::gcode}},
             "where the path comes from: path.pattern or path.region, or path.gcode_file"),
      file_name("path.gcode_file", field(&S::path, &PS::gcode_file),
                "a slicer's G-code: the extruding moves of its first layer are printed"),
      origin,
      flag("path.gcode_feed_rate", field(&S::path, &PS::gcode_feed_rate),
           "each G-code move at its F (false: at path.speed_mm_s)"),
      real("path.travel_clearance_mm", field(&S::path, &PS::travel_clearance_mm), positive(), "mm",
           "between pieces the nozzle lifts this far along the normal, moves and lowers"),
      real("path.min_piece_length_mm", field(&S::path, &PS::min_piece_length_mm), non_negative(),
           "mm", "shorter pieces of an infill are merged into a neighbour or dropped"),
  };
}

std::vector<Key> layer_keys() {
  using S = Scenario;
  using LS = LayersSection;
  return {
      integer("layers.count", field(&S::layers, &LS::count), IntBound{1, 1000},
              "fill none: how many times the region's plan is printed, one layer on the other "
              "(1: one layer, as always); flush: not used (the wound's depth sets the layers)"),
      choice("layers.fill", field(&S::layers, &LS::fill),
             {{"none", LayerFill::none}, {"flush", LayerFill::flush}},
             "none: layers.count layers over the whole region; flush: the wound's volume "
             "sliced from the intact skin down, each layer where it is deeper than half a layer"),
      real("layers.height_mm", field(&S::layers, &LS::height_mm), non_negative(), "mm",
           "each layer's thickness and the gap h_d held over the layer below "
           "(0: layer_height.target_mm)"),
      flag("layers.rescan", field(&S::layers, &LS::rescan),
           "between layers, scan skin plus bead for the next layer's plan (false: the planner "
           "assumes the last layer as planned)"),
  };
}

}  // namespace ppfc::app::detail
