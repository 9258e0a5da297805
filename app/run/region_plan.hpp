#pragma once

// What a run prints when it is not today's single pattern (path.region wound
// or outline, path.source gcode): the print region and its infill, or a
// slicer's moves, as pieces with travel between them (app/toolpath),
// planned on the skin the planner sees in its skin frame, and each piece
// placed in the robot's base frame as a path of its own for the
// controllers. World::path is the pieces joined one after the other: the
// segment from one piece's end to the next one's start (a link) is never
// printed (the extruder is off and the nozzle travels above the skin), and
// the run's path metrics leave the links out.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ppfc/path.hpp"
#include "scenario/scenario.hpp"
#include "surface/path_planner.hpp"
#include "surface/surface_query.hpp"
#include "toolpath/infill.hpp"
#include "toolpath/region.hpp"
#include "toolpath/toolpath.hpp"

namespace ppfc::app {

struct RegionPlan {
  // skin frame (m), on the skin the planner saw
  std::optional<PrintRegion> region;  // none for G-code
  RegionMeasure measure;              // the region's area and perimeter there
  // wound: the same search on the exact skin, and the rms distance between
  // the two edges (0 when the planner saw the exact skin)
  std::optional<PrintRegion> exact_region;
  double edge_rms = 0.0;      // m
  Toolpath toolpath;          // the pieces and travel, skin frame
  InfillLevels levels;        // the infill's lines, for the line spacing
  double line_spacing = 0.0;  // the infill's target, m
  // base frame, for the controllers: a path per piece (inward normals), its
  // speed, and where it starts in World::path
  std::vector<Path> paths;
  std::vector<double> speeds;  // mm/s
  std::vector<int> first_point;
  // what the run says about the plan (pieces merged or dropped, the
  // G-code's machine commands skipped), a line each
  std::vector<std::string> notes;
  // a print in layers (layers.*): each piece's layer is its
  // ToolpathPiece::layer (0 first); each World::path point's bead under it
  // as planned (m along its normal: the layers below it), empty in one layer
  int layers = 1;
  std::vector<double> planned_bead;
  std::vector<PrintRegion> layer_regions;  // skin frame, one per layer (empty in one layer)

  int pieces() const { return static_cast<int>(paths.size()); }
  // the piece that World::path's segment k belongs to (a link: the one before it)
  int piece_of_segment(int k) const;
  // segment k of World::path joins two pieces
  bool is_link(int k) const;
  // the layer piece i prints (0 first)
  int layer_of_piece(int i) const { return toolpath.pieces[static_cast<std::size_t>(i)].layer; }
};

// the scenario prints pieces (a region or G-code), not today's pattern
bool prints_pieces(const Scenario& s);

// Plans the pieces on `seen` (the surface the planner sees, base frame)
// whose skin frame is seen_frame; exact/exact_frame: the exact skin, to
// find the wound on it too (may be the same). Throws ScenarioError naming
// the file, line and column of a bad outline or G-code, ppfc::Error when no
// region is found or a piece leaves the skin.
RegionPlan plan_region(const Scenario& s, const SurfaceQuery& seen,
                       const Eigen::Isometry3d& seen_frame, const SurfaceQuery& exact,
                       const Eigen::Isometry3d& exact_frame);

// the pieces joined, piece after piece (World::plan)
PlannedPath joined_path(const RegionPlan& plan);

}  // namespace ppfc::app
