#include "toolpath/toolpath.hpp"

#include <cmath>
#include <sstream>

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

ToolpathPiece piece_on_skin(const Polyline2& xy, bool closed, const SkinChart& chart,
                            double spacing, const std::string& what) {
  if (!(spacing > 0.0)) throw Error(what + ": the point spacing must be positive");
  // the curve finely on the skin, and its length along the skin
  Polyline2 fine = densified(xy, 0.1 * spacing, closed);
  if (closed) {
    fine.conservativeResize(2, fine.cols() + 1);
    fine.col(fine.cols() - 1) = fine.col(0);
  }
  std::vector<double> s(static_cast<std::size_t>(fine.cols()), 0.0);
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < fine.cols(); ++i) {
    const std::optional<ChartPoint> p = chart.at(fine.col(i));
    if (!p) off_skin(what, fine.col(i));
    if (i > 0) s[i] = s[i - 1] + (p->point - last).norm();
    last = p->point;
  }
  // even steps along it, each point put on the skin
  const int steps = std::max(1, static_cast<int>(std::lround(s.back() / spacing)));
  ToolpathPiece piece;
  piece.closed = closed;
  piece.points.resize(3, steps + 1);
  piece.normals.resize(3, steps + 1);
  std::size_t seg = 1;
  for (int k = 0; k <= steps; ++k) {
    const double target = s.back() * k / steps;
    while (seg + 1 < s.size() && s[seg] < target) ++seg;
    const double span = s[seg] - s[seg - 1];
    const double t = span > 0.0 ? std::clamp((target - s[seg - 1]) / span, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = fine.col(seg - 1) + t * (fine.col(seg) - fine.col(seg - 1));
    const std::optional<ChartPoint> p = chart.at(q);
    if (!p) off_skin(what, q);
    piece.points.col(k) = p->point;
    piece.normals.col(k) = p->normal;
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
