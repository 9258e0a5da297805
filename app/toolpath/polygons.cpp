#include "toolpath/polygons.hpp"

#include <clipper.hpp>
#include <cmath>

namespace ppfc::app {
namespace {

constexpr double kScale = 1e9;  // Clipper units per metre

ClipperLib::Path to_path(const Polyline2& line) {
  ClipperLib::Path path;
  path.reserve(static_cast<std::size_t>(line.cols()));
  for (Eigen::Index i = 0; i < line.cols(); ++i) {
    const ClipperLib::IntPoint p(std::llround(kScale * line(0, i)),
                                 std::llround(kScale * line(1, i)));
    if (path.empty() || !(path.back() == p)) path.push_back(p);
  }
  return path;
}

ClipperLib::Paths to_paths(const Polygons& loops) {
  ClipperLib::Paths paths;
  for (const Polyline2& l : loops) paths.push_back(to_path(l));
  return paths;
}

Polyline2 from_path(const ClipperLib::Path& path) {
  Polyline2 out(2, static_cast<Eigen::Index>(path.size()));
  for (std::size_t i = 0; i < path.size(); ++i) {
    out.col(static_cast<Eigen::Index>(i)) << path[i].X / kScale, path[i].Y / kScale;
  }
  return out;
}

Polygons from_paths(const ClipperLib::Paths& paths) {
  Polygons out;
  for (const ClipperLib::Path& p : paths) {
    if (p.size() >= 3) out.push_back(from_path(p));
  }
  return out;
}

Polygons union_with(const Polygons& loops, ClipperLib::PolyFillType fill) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(to_paths(loops), ClipperLib::ptSubject, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctUnion, out, fill, fill);
  return from_paths(out);
}

}  // namespace

double signed_area(const Polyline2& loop) {
  double twice = 0.0;
  const Eigen::Index n = loop.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index j = (i + 1) % n;
    twice += loop(0, i) * loop(1, j) - loop(0, j) * loop(1, i);
  }
  return 0.5 * twice;
}

double planar_length(const Polyline2& line, bool closed) {
  double sum = 0.0;
  for (Eigen::Index i = 1; i < line.cols(); ++i) sum += (line.col(i) - line.col(i - 1)).norm();
  if (closed && line.cols() > 1) sum += (line.col(0) - line.col(line.cols() - 1)).norm();
  return sum;
}

Polygons union_positive(const Polygons& loops) {
  return union_with(loops, ClipperLib::pftPositive);
}

Polygons union_nonzero(const Polygons& loops) { return union_with(loops, ClipperLib::pftNonZero); }

Polygons offset_planar(const Polygons& area, double delta, double tolerance) {
  ClipperLib::ClipperOffset offset(2.0, kScale * tolerance);
  offset.AddPaths(to_paths(area), ClipperLib::jtRound, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  offset.Execute(out, kScale * delta);
  return from_paths(out);
}

std::vector<Polyline2> clip_lines(const std::vector<Polyline2>& lines, const Polygons& area) {
  ClipperLib::Clipper clipper;
  for (const Polyline2& l : lines) clipper.AddPath(to_path(l), ClipperLib::ptSubject, false);
  clipper.AddPaths(to_paths(area), ClipperLib::ptClip, true);
  ClipperLib::PolyTree tree;
  clipper.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::Paths open;
  ClipperLib::OpenPathsFromPolyTree(tree, open);
  std::vector<Polyline2> out;
  for (const ClipperLib::Path& p : open) {
    if (p.size() >= 2) out.push_back(from_path(p));
  }
  return out;
}

namespace {

ClipperLib::IntPoint clipper_point(const Eigen::Vector2d& p) {
  return {std::llround(kScale * p.x()), std::llround(kScale * p.y())};
}

// the winding test of q over loops already converted, each with its orientation
bool winding_inside(const ClipperLib::Paths& paths, const std::vector<char>& positive,
                    const ClipperLib::IntPoint& q) {
  int winding = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const int where = ClipperLib::PointInPolygon(q, paths[i]);
    if (where < 0) return true;  // on the boundary
    if (where > 0) winding += positive[i] ? 1 : -1;
  }
  return winding != 0;
}

}  // namespace

bool inside(const Polygons& area, const Eigen::Vector2d& p) { return AreaTest(area).contains(p); }

struct AreaTest::Loops {
  ClipperLib::Paths paths;
  std::vector<char> positive;
};

AreaTest::AreaTest(const Polygons& area) : loops_(std::make_unique<Loops>()) {
  for (const Polyline2& loop : area) {
    loops_->paths.push_back(to_path(loop));
    loops_->positive.push_back(ClipperLib::Orientation(loops_->paths.back()) ? 1 : 0);
  }
}

AreaTest::~AreaTest() = default;

bool AreaTest::contains(const Eigen::Vector2d& p) const {
  return winding_inside(loops_->paths, loops_->positive, clipper_point(p));
}

double polygons_area(const Polygons& area) {
  double sum = 0.0;
  for (const Polyline2& loop : area) sum += signed_area(loop);
  return sum;
}

Polygons intersection(const Polygons& a, const Polygons& b) {
  ClipperLib::Clipper clipper;
  clipper.AddPaths(to_paths(a), ClipperLib::ptSubject, true);
  clipper.AddPaths(to_paths(b), ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  clipper.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return from_paths(out);
}

double intersection_area(const Polygons& area, const Polyline2& polygon) {
  return polygons_area(intersection({polygon}, area));
}

Polyline2 densified(const Polyline2& line, double max_edge, bool closed) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Index n = line.cols();
  const Eigen::Index edges = closed ? n : n - 1;
  for (Eigen::Index i = 0; i < edges; ++i) {
    const Eigen::Vector2d a = line.col(i), b = line.col((i + 1) % n);
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_edge)));
    for (int k = 0; k < pieces; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
  }
  if (!closed && n > 0) out.push_back(line.col(n - 1));
  Polyline2 m(2, static_cast<Eigen::Index>(out.size()));
  for (std::size_t i = 0; i < out.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = out[i];
  return m;
}

Polyline2 thinned(const Polyline2& line, double min_edge, bool closed) {
  std::vector<Eigen::Index> kept;
  const Eigen::Index n = line.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    if (!kept.empty() && (line.col(i) - line.col(kept.back())).norm() < min_edge) {
      if (!last || closed) continue;
      if (kept.size() > 1) kept.pop_back();  // the open line's end stays where it is
    }
    kept.push_back(i);
  }
  if (closed && kept.size() > 1 && (line.col(kept.back()) - line.col(0)).norm() < min_edge)
    kept.pop_back();
  Polyline2 out(2, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k)
    out.col(static_cast<Eigen::Index>(k)) = line.col(kept[k]);
  return out;
}

Eigen::Vector2d point_at_length(const Polyline2& line, double s) {
  for (Eigen::Index i = 1; i < line.cols(); ++i) {
    const double l = (line.col(i) - line.col(i - 1)).norm();
    if (s <= l && l > 0.0) return line.col(i - 1) + (line.col(i) - line.col(i - 1)) * (s / l);
    s -= l;
  }
  return line.col(line.cols() - 1);
}

}  // namespace ppfc::app
