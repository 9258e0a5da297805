#include "toolpath/zigzag.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

constexpr int kMaxLines = 100'000;

// the line's pieces inside the area, each along +t, in order along t
std::vector<Polyline2> cut(const Polyline2& line, const Polygons& area, const Eigen::Vector2d& t) {
  std::vector<Polyline2> pieces = clip_lines({line}, area);
  for (Polyline2& p : pieces) {
    if (t.dot(p.col(p.cols() - 1) - p.col(0)) < 0.0) p = Polyline2(p.rowwise().reverse());
  }
  std::sort(pieces.begin(), pieces.end(), [&](const Polyline2& a, const Polyline2& b) {
    return t.dot(a.col(0)) < t.dot(b.col(0));
  });
  return pieces;
}

// the part of a line running along +t between lo <= t.x <= hi, each point further along t
Polyline2 between(const Polyline2& line, const Eigen::Vector2d& t, double lo, double hi) {
  std::vector<Eigen::Vector2d> pts;
  for (Eigen::Index i = 0; i + 1 < line.cols(); ++i) {
    const Eigen::Vector2d a = line.col(i), b = line.col(i + 1);
    const double ta = t.dot(a), tb = t.dot(b);
    if (tb <= ta || tb < lo || ta > hi) continue;
    const Eigen::Vector2d from = ta < lo ? Eigen::Vector2d(a + (b - a) * (lo - ta) / (tb - ta)) : a;
    const Eigen::Vector2d to = tb > hi ? Eigen::Vector2d(a + (b - a) * (hi - ta) / (tb - ta)) : b;
    // kept monotone along t: a moved line can step back by a fraction of a micrometre
    if (pts.empty()) pts.push_back(from);
    if (t.dot(to) > t.dot(pts.back())) pts.push_back(to);
  }
  Polyline2 out(2, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = pts[i];
  return out;
}

// The line's pieces that cover its band: the stretches along t where the
// band (the line moved half a spacing to either side along the skin) meets
// the area to fill, so that a line reaches as far as any of the fill within
// its half spacing (where the fill's edge runs slanted to the lines, its
// centre reaches past that edge); then kept inside `keep`. Each along +t, in
// order along t.
std::vector<Polyline2> band_pieces(const Polyline2& line, const Polygons& fill,
                                   const Polygons& keep, const Eigen::Vector2d& t,
                                   const SkinChart& chart, double spacing,
                                   const SkinOffsetSettings& offset) {
  const Polyline2 left = line_along_skin(line, 0.5 * spacing, chart, offset);
  const Polyline2 right = line_along_skin(line.rowwise().reverse(), 0.5 * spacing, chart, offset);
  if (left.cols() < 2 || right.cols() < 2) return cut(line, keep, t);
  Polyline2 band(2, left.cols() + right.cols());
  band << right, left.rowwise().reverse();
  std::vector<std::pair<double, double>> spans;
  for (const Polyline2& p : intersection({band}, fill)) {
    const Eigen::VectorXd along = t.transpose() * p;
    spans.emplace_back(along.minCoeff(), along.maxCoeff());
  }
  std::sort(spans.begin(), spans.end());
  std::vector<Polyline2> out;
  for (std::size_t i = 0; i < spans.size();) {
    double lo = spans[i].first, hi = spans[i].second;
    for (++i; i < spans.size() && spans[i].first <= hi; ++i) hi = std::max(hi, spans[i].second);
    const Polyline2 piece = between(line, t, lo, hi);
    if (piece.cols() < 2) continue;
    for (const Polyline2& q : cut(piece, keep, t)) out.push_back(q);
  }
  return out;
}

// the largest distance along the skin from the line to a corner of the area
// on its left (0 when none is)
double beyond(const Polyline2& line, const Polygons& area, const SkinChart& chart) {
  double best = 0.0;
  for (const Polyline2& loop : area) {
    for (Eigen::Index v = 0; v < loop.cols(); ++v) {
      const Eigen::Vector2d p = loop.col(v);
      double d2 = std::numeric_limits<double>::infinity();
      Eigen::Vector2d foot = p;
      double side = 0.0;
      for (Eigen::Index i = 1; i < line.cols(); ++i) {
        const Eigen::Vector2d a = line.col(i - 1), ab = line.col(i) - a;
        const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const Eigen::Vector2d q = a + u * ab;
        if ((q - p).squaredNorm() < d2) {
          d2 = (q - p).squaredNorm();
          foot = q;
          side = ab.x() * (p - a).y() - ab.y() * (p - a).x();
        }
      }
      if (side <= 0.0) continue;
      const std::optional<ChartPoint> cp = chart.at(p), cq = chart.at(foot);
      if (cp && cq) best = std::max(best, (cp->point - cq->point).norm());
    }
  }
  return best;
}

}  // namespace

ZigzagLines zigzag_lines(const Polygons& area, const Polygons& keep, const SkinChart& chart,
                         double angle, double spacing, const SkinOffsetSettings& offset) {
  ZigzagLines out;
  if (area.empty()) return out;
  const Eigen::Vector2d t(std::cos(angle), std::sin(angle)), left(-t.y(), t.x());
  // the first line: through the area's rightmost corner, across all of it
  Eigen::Vector2d lo = area[0].col(0), hi = lo, right = lo;
  for (const Polyline2& loop : area) {
    for (Eigen::Index v = 0; v < loop.cols(); ++v) {
      lo = lo.cwiseMin(loop.col(v));
      hi = hi.cwiseMax(loop.col(v));
      if (left.dot(loop.col(v)) < left.dot(right)) right = loop.col(v);
    }
  }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double reach = 0.5 * (hi - lo).norm() + 4.0 * spacing;
  const Eigen::Vector2d origin = right + t.dot(centre - right) * t;
  Polyline2 base(2, 2);
  base << origin - reach * t, origin + reach * t;
  base = densified(base, offset.sample_spacing, false);
  // how far the area reaches along the skin: lines one spacing apart until one misses it
  Polyline2 line = base;
  int last = -1;
  for (int k = 0; k < kMaxLines; ++k) {
    if (!cut(line, area, t).empty()) {
      last = k;
    } else if (last >= 0) {
      break;
    }
    line = line_along_skin(line, spacing, chart, offset);
    if (line.cols() < 2) throw Error("zigzag: a line leaves the skin");
  }
  if (last < 0) return out;
  Polyline2 last_line = base;
  for (int k = 0; k < last; ++k) last_line = line_along_skin(last_line, spacing, chart, offset);
  const double extent = last * spacing + beyond(last_line, area, chart);
  // the lines, centred on the extent
  const int count = static_cast<int>(std::floor(extent / spacing + 1e-9)) + 1;
  out.first_offset = 0.5 * (extent - (count - 1) * spacing);
  line = out.first_offset > 0.0 ? line_along_skin(base, out.first_offset, chart, offset) : base;
  for (int k = 0; k < count; ++k) {
    out.lines.push_back(band_pieces(line, area, keep, t, chart, spacing, offset));
    if (k + 1 < count) line = line_along_skin(line, spacing, chart, offset);
  }
  return out;
}

namespace {

bool link_inside(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Polygons& link_area) {
  Polyline2 link(2, 2);
  link << a, b;
  const double length = (b - a).norm();
  if (length <= 0.0) return true;
  double in = 0.0;
  for (const Polyline2& p : clip_lines({link}, link_area)) in += planar_length(p, false);
  return in >= length * (1.0 - 1e-6) - 1e-9;
}

Polyline2 joined(const Polyline2& a, const Polyline2& b) {
  Polyline2 out(2, a.cols() + b.cols());
  out << a, b;
  return out;
}

}  // namespace

std::vector<Polyline2> chain_zigzag(const ZigzagLines& z, const Polygons& link_area,
                                    double max_link) {
  std::vector<std::vector<char>> used(z.lines.size());
  for (std::size_t k = 0; k < z.lines.size(); ++k) used[k].assign(z.lines[k].size(), 0);
  std::vector<Polyline2> chains;
  for (std::size_t k0 = 0; k0 < z.lines.size(); ++k0) {
    for (std::size_t i0 = 0; i0 < z.lines[k0].size(); ++i0) {
      if (used[k0][i0]) continue;
      used[k0][i0] = 1;
      Polyline2 chain = z.lines[k0][i0];
      bool forward = true;
      for (std::size_t k = k0 + 1; k < z.lines.size(); ++k) {
        // the next line runs the other way: its pieces start at their far end
        const Eigen::Vector2d end = chain.col(chain.cols() - 1);
        int best = -1;
        double best_d = max_link;
        for (std::size_t i = 0; i < z.lines[k].size(); ++i) {
          if (used[k][i]) continue;
          const Polyline2& p = z.lines[k][i];
          const Eigen::Vector2d start = forward ? p.col(p.cols() - 1) : p.col(0);
          const double d = (start - end).norm();
          if (d <= best_d && link_inside(end, start, link_area)) {
            best = static_cast<int>(i);
            best_d = d;
          }
        }
        if (best < 0) break;
        used[k][best] = 1;
        const Polyline2& p = z.lines[k][best];
        chain = joined(chain, forward ? Polyline2(p.rowwise().reverse()) : p);
        forward = !forward;
      }
      chains.push_back(chain);
    }
  }
  return chains;
}

}  // namespace ppfc::app
