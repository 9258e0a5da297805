#include "toolpath/infill.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "ppfc/error.hpp"
#include "toolpath/turns.hpp"
#include "toolpath/zigzag.hpp"

namespace ppfc::app {
namespace {

// points of a piece closer than this are one (the offsets' and the
// clipping's roughness, which would read as tiny corners)
constexpr double kMinEdge = 10e-6;  // m

void validate(const InfillSettings& s) {
  const auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream m;
      m << "infill: " << what << " must be positive and finite, got " << v;
      throw Error(m.str());
    }
  };
  positive(s.line_spacing, "line_spacing");
  positive(s.bead_width, "bead_width");
  positive(s.turn_radius, "turn_radius");
  positive(s.point_spacing, "point_spacing");
  positive(s.travel_clearance, "travel_clearance");
  if (!std::isfinite(s.angle)) throw Error("infill: angle is not finite");
  if (!(s.overlap >= 0.0 && s.overlap < 1.0)) throw Error("infill: overlap must be in [0, 1)");
  if (!(s.min_piece_length >= 0.0)) throw Error("infill: min_piece_length must be >= 0");
  if (s.pattern == InfillPattern::contour_zigzag && s.perimeters < 1) {
    throw Error("infill: contour_zigzag needs perimeters >= 1, got " +
                std::to_string(s.perimeters));
  }
}

struct Piece2 {
  Polyline2 xy;
  bool closed = false;
  PieceKind kind = PieceKind::infill;
  int ring = -1;
  int id = 0;  // which piece it is, whatever the order
};

// the loops parallel to the edge: the first half a bead inside it, then a spacing apart
std::vector<Polygons> rings(const PrintRegion& region, const SkinChart& chart,
                            const InfillSettings& s) {
  std::vector<Polygons> out;
  if (s.pattern == InfillPattern::zigzag) return out;
  const int count =
      s.pattern == InfillPattern::contour ? std::numeric_limits<int>::max() : s.perimeters;
  Polygons ring = shrink_along_skin(region.loops, 0.5 * s.bead_width, chart, s.offset);
  while (!ring.empty() && static_cast<int>(out.size()) < count) {
    out.push_back(ring);
    ring = shrink_along_skin(ring, s.line_spacing, chart, s.offset);
  }
  return out;
}

// a loop turned to start at its point nearest p
Polyline2 started_near(const Polyline2& loop, const Eigen::Vector2d& p) {
  Eigen::Index best = 0;
  (loop.colwise() - p).colwise().squaredNorm().minCoeff(&best);
  Polyline2 out(2, loop.cols());
  for (Eigen::Index k = 0; k < loop.cols(); ++k) out.col(k) = loop.col((best + k) % loop.cols());
  return out;
}

// perimeters in ring order, then the rest, each next nearest the last end
std::vector<Piece2> ordered(std::vector<Piece2> pieces) {
  std::vector<Piece2> out;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  if (!pieces.empty()) at = pieces[0].xy.col(0);
  while (!pieces.empty()) {
    int lowest_ring = std::numeric_limits<int>::max();
    for (const Piece2& p : pieces)
      if (p.kind == PieceKind::perimeter) lowest_ring = std::min(lowest_ring, p.ring);
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    bool reverse = false;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece2& p = pieces[i];
      if (lowest_ring != std::numeric_limits<int>::max() &&
          (p.kind != PieceKind::perimeter || p.ring != lowest_ring))
        continue;
      const double to_start =
          p.closed ? (p.xy.colwise() - at).colwise().norm().minCoeff() : (p.xy.col(0) - at).norm();
      const double to_end = p.closed ? to_start : (p.xy.col(p.xy.cols() - 1) - at).norm();
      if (std::min(to_start, to_end) < best_d) {
        best = i;
        best_d = std::min(to_start, to_end);
        reverse = to_end < to_start;
      }
    }
    Piece2 next = pieces[best];
    pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(best));
    if (next.closed) next.xy = started_near(next.xy, at);
    if (reverse) next.xy = Polyline2(next.xy.rowwise().reverse());
    at = next.closed ? next.xy.col(0) : next.xy.col(next.xy.cols() - 1);
    out.push_back(next);
  }
  return out;
}

}  // namespace

namespace {

double skin_length(const Polyline2& xy, bool closed, const SkinChart& chart) {
  double sum = 0.0;
  std::optional<ChartPoint> last, first;
  for (Eigen::Index i = 0; i < xy.cols(); ++i) {
    const std::optional<ChartPoint> p = chart.at(xy.col(i));
    if (!p) continue;
    if (last) sum += (p->point - last->point).norm();
    if (!first) first = p;
    last = p;
  }
  if (closed && first && last) sum += (first->point - last->point).norm();
  return sum;
}

struct ShortNote {
  double length = 0.0;
  int into_id = -1;  // -1: dropped
};

// pieces shorter than the minimum appended to a longer open piece whose end
// is a short link away inside the link area, or dropped
std::vector<Piece2> without_short(std::vector<Piece2> pieces, const SkinChart& chart,
                                  const InfillSettings& s, const Polygons& link_area,
                                  std::vector<ShortNote>& notes) {
  std::vector<Piece2> kept, shorts;
  std::vector<double> lengths;
  for (Piece2& p : pieces) {
    const double l = skin_length(p.xy, p.closed, chart);
    (l < s.min_piece_length ? shorts : kept).push_back(p);
    if (l < s.min_piece_length) lengths.push_back(l);
  }
  const double max_link = 2.0 * s.line_spacing;
  for (std::size_t k = 0; k < shorts.size(); ++k) {
    ShortNote note{lengths[k], -1};
    const Piece2& p = shorts[k];
    for (Piece2& q : kept) {
      if (p.closed || q.closed || p.kind != q.kind) continue;
      const Eigen::Vector2d q_end = q.xy.col(q.xy.cols() - 1);
      const Eigen::Vector2d p0 = p.xy.col(0), p1 = p.xy.col(p.xy.cols() - 1);
      const bool forward = (p0 - q_end).norm() <= (p1 - q_end).norm();
      const Eigen::Vector2d start = forward ? p0 : p1;
      Polyline2 link(2, 2);
      link << q_end, start;
      double inside_length = 0.0;
      for (const Polyline2& c : clip_lines({link}, link_area))
        inside_length += planar_length(c, false);
      if ((start - q_end).norm() > max_link || inside_length < 0.999 * (start - q_end).norm())
        continue;
      const Polyline2 tail = forward ? p.xy : Polyline2(p.xy.rowwise().reverse());
      Polyline2 both(2, q.xy.cols() + tail.cols());
      both << q.xy, tail;
      q.xy = both;
      note.into_id = q.id;
      break;
    }
    notes.push_back(note);
  }
  return kept;
}

}  // namespace

InfillPlan plan_infill(const PrintRegion& region, const SkinChart& chart, const InfillSettings& s) {
  validate(s);
  InfillPlan plan;
  const double w = s.bead_width, spacing = s.line_spacing;
  const std::vector<Polygons> loops = rings(region, chart, s);
  // the pieces in the plane: every ring's loops, then the zigzag's chains
  std::vector<Piece2> pieces;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    plan.levels.rings.emplace_back(loops[k].begin(), loops[k].end());
    for (const Polyline2& l : loops[k]) {
      pieces.push_back({l, true, PieceKind::perimeter, static_cast<int>(k), 0});
    }
  }
  // the zigzag fills `area` and keeps its lines in `keep`: alone, both the
  // region shrunk by half a bead; inside loops, the innermost loop's bead
  // reached into by `overlap` bead widths, the lines on or inside that loop
  Polygons area, keep;
  if (s.pattern == InfillPattern::zigzag) {
    area = keep = shrink_along_skin(region.loops, 0.5 * w, chart, s.offset);
  } else if (s.pattern == InfillPattern::contour_zigzag && !loops.empty()) {
    keep = loops.back();
    area = shrink_along_skin(keep, (0.5 - s.overlap) * w, chart, s.offset);
  }
  // links stay in `keep` but for the skin offset's own roughness
  const Polygons link_area = offset_planar(keep, 0.01 * w, 1e-7);
  if (!area.empty()) {
    const ZigzagLines z = zigzag_lines(area, keep, chart, s.angle, spacing, s.offset);
    plan.levels.zigzag = z.lines;
    for (const Polyline2& c : chain_zigzag(z, link_area, 4.0 * spacing)) {
      pieces.push_back({c, false, PieceKind::infill, -1, 0});
    }
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) pieces[i].id = static_cast<int>(i);
  std::vector<ShortNote> notes;
  pieces = ordered(without_short(pieces, chart, s, link_area, notes));
  // corners rounded, then on the skin
  plan.path.min_turn_radius = std::numeric_limits<double>::infinity();
  for (const Piece2& p : pieces) {
    const RoundedCurve r = round_corners(
        densified(thinned(p.xy, kMinEdge, p.closed), 2.0 * s.offset.sample_spacing, p.closed),
        p.closed, s.turn_radius, s.corner_angle, 0.25 * s.point_spacing, s.corner_deviation);
    plan.path.min_turn_radius = std::min(plan.path.min_turn_radius, r.min_radius);
    ToolpathPiece piece = piece_on_skin(r.curve, p.closed, chart, s.point_spacing, "infill");
    piece.kind = p.kind;
    piece.ring = p.ring;
    plan.path.pieces.push_back(std::move(piece));
  }
  for (const ShortNote& n : notes) {
    ShortPiece sp{n.length, n.into_id >= 0, -1};
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].id == n.into_id) sp.into = static_cast<int>(i);
    }
    plan.path.short_pieces.push_back(sp);
  }
  add_travel(plan.path, chart, s.travel_clearance, s.point_spacing);
  return plan;
}

}  // namespace ppfc::app
