#include "toolpath/toolpath.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

double polyline_length(const Eigen::Matrix3Xd& p) {
  double sum = 0.0;
  for (Eigen::Index i = 1; i < p.cols(); ++i) sum += (p.col(i) - p.col(i - 1)).norm();
  return sum;
}

[[noreturn]] void off_skin(const std::string& what, const Eigen::Vector2d& xy) {
  std::ostringstream s;
  s.precision(5);
  s << what << ": the point (" << 1e3 * xy.x() << ", " << 1e3 * xy.y()
    << ") mm in the skin frame lies off the skin";
  throw Error(s.str());
}

}  // namespace

double ToolpathPiece::length() const { return polyline_length(points); }

double TravelMove::length() const { return polyline_length(points); }

double Toolpath::extruding_length() const {
  double sum = 0.0;
  for (const ToolpathPiece& p : pieces) sum += p.length();
  return sum;
}

double Toolpath::travel_length() const {
  double sum = 0.0;
  for (const TravelMove& t : travel) sum += t.length();
  return sum;
}

namespace {

constexpr double kKeptTurn = 20.0 * M_PI / 180.0;  // a vertex turning more is kept as it is

// the vertices of the curve (closed: the first again at the end) where it
// turns by more than kKeptTurn, its ends included, none nearer the last one
// kept than `gap` (in the plane)
std::vector<Eigen::Index> kept_vertices(const Polyline2& xy, double gap) {
  std::vector<Eigen::Index> kept{0};
  const Eigen::Index last = xy.cols() - 1;
  for (Eigen::Index i = 1; i < last; ++i) {
    const Eigen::Vector2d a = xy.col(i) - xy.col(i - 1), b = xy.col(i + 1) - xy.col(i);
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    const bool apart =
        (xy.col(i) - xy.col(kept.back())).norm() >= gap && (xy.col(last) - xy.col(i)).norm() >= gap;
    if (std::abs(turn) > kKeptTurn && apart) kept.push_back(i);
  }
  kept.push_back(last);
  return kept;
}

// the span of xy from vertex i0 to i1 on the skin, evenly about `spacing`
// apart along it, appended to the piece (without its first point unless the
// piece is empty)
void append_span(const Polyline2& xy, Eigen::Index i0, Eigen::Index i1, const SkinChart& chart,
                 double spacing, const std::string& what, std::vector<ChartPoint>& out) {
  const Polyline2 fine = densified(xy.middleCols(i0, i1 - i0 + 1), 0.1 * spacing, false);
  std::vector<double> s(static_cast<std::size_t>(fine.cols()), 0.0);
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < fine.cols(); ++i) {
    const std::optional<ChartPoint> p = chart.at(fine.col(i));
    if (!p) off_skin(what, fine.col(i));
    if (i > 0) s[i] = s[i - 1] + (p->point - last).norm();
    last = p->point;
  }
  const int steps = std::max(1, static_cast<int>(std::lround(s.back() / spacing)));
  std::size_t seg = 1;
  for (int k = out.empty() ? 0 : 1; k <= steps; ++k) {
    const double target = s.back() * k / steps;
    while (seg + 1 < s.size() && s[seg] < target) ++seg;
    const double span = s[seg] - s[seg - 1];
    const double t = span > 0.0 ? std::clamp((target - s[seg - 1]) / span, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = fine.col(seg - 1) + t * (fine.col(seg) - fine.col(seg - 1));
    const std::optional<ChartPoint> p = chart.at(q);
    if (!p) off_skin(what, q);
    out.push_back(*p);
  }
}

}  // namespace

ToolpathPiece piece_on_skin(const Polyline2& xy, bool closed, const SkinChart& chart,
                            double spacing, const std::string& what) {
  if (!(spacing > 0.0)) throw Error(what + ": the point spacing must be positive");
  if (xy.cols() < 2) throw Error(what + ": a piece needs at least 2 points");
  Polyline2 curve = xy;
  if (closed) {
    curve.conservativeResize(2, curve.cols() + 1);
    curve.col(curve.cols() - 1) = curve.col(0);
  }
  // each stretch between the corners kept evenly resampled on the skin
  const std::vector<Eigen::Index> kept = kept_vertices(curve, 0.05 * spacing);
  std::vector<ChartPoint> points;
  for (std::size_t k = 1; k < kept.size(); ++k) {
    append_span(curve, kept[k - 1], kept[k], chart, spacing, what, points);
  }
  ToolpathPiece piece;
  piece.closed = closed;
  piece.points.resize(3, static_cast<Eigen::Index>(points.size()));
  piece.normals.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    piece.points.col(static_cast<Eigen::Index>(i)) = points[i].point;
    piece.normals.col(static_cast<Eigen::Index>(i)) = points[i].normal;
  }
  return piece;
}

TravelMove travel_between(const ToolpathPiece& from, const ToolpathPiece& to,
                          const SkinChart& chart, double clearance, double spacing) {
  const Eigen::Vector3d a = from.points.col(from.points.cols() - 1);
  const Eigen::Vector3d na = from.normals.col(from.normals.cols() - 1);
  const Eigen::Vector3d b = to.points.col(0), nb = to.normals.col(0);
  std::vector<Eigen::Vector3d> pts;
  const int lifts = std::max(1, static_cast<int>(std::ceil(clearance / spacing)));
  for (int k = 0; k <= lifts; ++k) pts.push_back(a + clearance * k / lifts * na);
  // at the clearance over the straight line between the ends
  const Eigen::Vector2d xa = a.head<2>(), xb = b.head<2>();
  const int moves = static_cast<int>(std::ceil((xb - xa).norm() / spacing));
  for (int k = 1; k < moves; ++k) {
    const Eigen::Vector2d q = xa + (xb - xa) * (static_cast<double>(k) / moves);
    const std::optional<ChartPoint> p = chart.at(q);
    if (!p) off_skin("travel", q);
    pts.push_back(p->point + clearance * p->normal);
  }
  for (int k = lifts; k >= 0; --k) pts.push_back(b + clearance * k / lifts * nb);
  TravelMove t;
  t.points.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) t.points.col(static_cast<Eigen::Index>(i)) = pts[i];
  return t;
}

void add_travel(Toolpath& path, const SkinChart& chart, double clearance, double spacing) {
  path.travel.clear();
  for (std::size_t i = 0; i + 1 < path.pieces.size(); ++i) {
    path.travel.push_back(
        travel_between(path.pieces[i], path.pieces[i + 1], chart, clearance, spacing));
  }
}

}  // namespace ppfc::app
