#include "toolpath/gcode_place.hpp"

#include <sstream>

#include "ppfc/error.hpp"
#include "yaml/error.hpp"

namespace ppfc::app {

std::vector<Polyline2> gcode_polylines(const GcodeProgram& program, const GcodePlacement& placement,
                                       std::vector<std::vector<double>>* feeds) {
  for (const GcodeMove& m : program.moves) {
    if (m.layer >= placement.max_layers) {
      std::ostringstream s;
      s.precision(4);
      s << "layer " << m.layer << " starts here (Z " << 1e3 * m.to.z()
        << " mm): " << placement.max_layers << " layer(s) are printed on the skin, this file has "
        << program.layers;
      throw ScenarioError({program.file, program.layer_lines[m.layer], 1}, "", s.str());
    }
  }
  std::vector<Polyline2> out;
  std::vector<Eigen::Vector2d> run;
  std::vector<double> feed;
  const auto flush = [&] {
    if (run.size() >= 2) {
      Polyline2 p(2, static_cast<Eigen::Index>(run.size()));
      for (std::size_t i = 0; i < run.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = run[i];
      out.push_back(p);
      if (feeds) feeds->push_back(feed);
    }
    run.clear();
    feed.clear();
  };
  for (const GcodeMove& m : program.moves) {
    const bool prints = m.extruding && m.layer >= 0;
    const Eigen::Vector2d from = placement.origin + m.from.head<2>();
    const Eigen::Vector2d to = placement.origin + m.to.head<2>();
    if (!prints || (!run.empty() && (run.back() - from).norm() > 1e-9)) flush();
    if (!prints) continue;
    if (run.empty()) {
      run.push_back(from);
      feed.push_back(m.feed);
    }
    run.push_back(to);
    feed.push_back(m.feed);
  }
  flush();
  return out;
}

Toolpath place_gcode(const GcodeProgram& program, const SkinChart& chart,
                     const GcodePlacement& placement) {
  std::vector<std::vector<double>> feeds;
  const std::vector<Polyline2> lines = gcode_polylines(program, placement, &feeds);
  if (lines.empty()) throw Error(program.file + ": no move extrudes after the preamble");
  Toolpath path;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ToolpathPiece piece = piece_on_skin(lines[i], false, chart, placement.point_spacing,
                                        program.file + ": piece " + std::to_string(i));
    piece.kind = PieceKind::gcode;
    piece.layer = 0;
    if (placement.use_feed_rate) {
      // each point takes the feed of the move at the same share of the piece's length
      const Polyline2& l = lines[i];
      const double total = planar_length(l, false);
      std::vector<double> at(static_cast<std::size_t>(l.cols()), 0.0);
      for (Eigen::Index k = 1; k < l.cols(); ++k)
        at[k] = at[k - 1] + (l.col(k) - l.col(k - 1)).norm();
      for (Eigen::Index k = 0; k < piece.points.cols(); ++k) {
        const double s = total * k / std::max<Eigen::Index>(1, piece.points.cols() - 1);
        std::size_t m = 1;
        while (m + 1 < at.size() && at[m] < s) ++m;
        piece.speed.push_back(feeds[i][m]);
      }
    }
    path.pieces.push_back(std::move(piece));
  }
  path.min_turn_radius = 0.0;  // a slicer's corners are kept as they come
  add_travel(path, chart, placement.travel_clearance, placement.point_spacing);
  return path;
}

}  // namespace ppfc::app
