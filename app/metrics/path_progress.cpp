#include "metrics/path_progress.hpp"

#include <algorithm>
#include <cmath>

#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

bool gap(const std::vector<char>& gaps, Eigen::Index k) {
  return !gaps.empty() && gaps[static_cast<size_t>(k)];
}

// cumulative arc length at each vertex (a gap adds none)
std::vector<double> vertex_arcs(const Eigen::Matrix3Xd& path, const std::vector<char>& gaps) {
  std::vector<double> s(static_cast<size_t>(path.cols()), 0.0);
  for (Eigen::Index k = 1; k < path.cols(); ++k) {
    s[k] = s[k - 1] + (gap(gaps, k - 1) ? 0.0 : (path.col(k) - path.col(k - 1)).norm());
  }
  return s;
}

// p's closest point among the segments that overlap [around - window,
// around + window]: its arc length, and the path's direction there (at a
// vertex, where every point of a corner's outer wedge lands, the mean of the
// two segments' directions)
struct Place {
  double arc = 0.0;
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
  Eigen::Index segment = 0;
};

Place place_near(const Eigen::Matrix3Xd& path, const std::vector<double>& s,
                 const std::vector<char>& gaps, const Eigen::Vector3d& p, double around,
                 double window) {
  const auto first = std::lower_bound(s.begin(), s.end(), around - window);
  const auto last = std::upper_bound(s.begin(), s.end(), around + window);
  const Eigen::Index k0 = std::max<Eigen::Index>(0, (first - s.begin()) - 1);
  const Eigen::Index k1 = std::min<Eigen::Index>(path.cols() - 1, last - s.begin());
  const auto direction = [&](Eigen::Index k) -> Eigen::Vector3d {
    const Eigen::Vector3d d = path.col(k + 1) - path.col(k);
    return d.norm() > 0 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
  };
  double best_d = INFINITY;
  Place best{around, Eigen::Vector3d::Zero()};
  for (Eigen::Index k = k0; k < k1; ++k) {
    if (gap(gaps, k)) continue;
    const Eigen::Vector3d a = path.col(k), ab = path.col(k + 1) - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0 ? std::clamp(ab.dot(p - a) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + f * ab - p).norm();
    if (d >= best_d) continue;
    best_d = d;
    best.arc = s[k] + f * (s[k + 1] - s[k]);
    best.segment = k;
    best.tangent = direction(k);
    if (f == 0.0 && k > 0) best.tangent = (best.tangent + direction(k - 1)).normalized();
    if (f == 1.0 && k + 2 < path.cols()) {
      best.tangent = (best.tangent + direction(k + 1)).normalized();
    }
  }
  return best;
}

}  // namespace

PathProgress path_progress(const std::vector<double>& t, const Eigen::Matrix3Xd& printed,
                           const Eigen::Matrix3Xd& path, const PathProgressOptions& options) {
  if (path.cols() < 2) throw Error("path progress: the path needs at least 2 points");
  if (static_cast<Eigen::Index>(t.size()) != printed.cols()) {
    throw Error("path progress: one time per printed point");
  }
  PathProgress out;
  const std::vector<double> s = vertex_arcs(path, options.gaps);
  const double length = s.back();
  if (printed.cols() == 0 || !(length > 0)) return out;

  // places along the path, each near the previous one; the speed along the
  // path is the tool's displacement along the path's direction there
  out.arc.resize(t.size());
  std::vector<Eigen::Vector3d> tangents(t.size());
  std::vector<Eigen::Index> segments(t.size());
  double around = 0.0;
  for (Eigen::Index i = 0; i < printed.cols(); ++i) {
    const Place place = place_near(path, s, options.gaps, printed.col(i), around, options.window);
    around = place.arc;
    out.arc[i] = place.arc;
    tangents[i] = place.tangent;
    segments[i] = place.segment;
  }
  // gaps before each segment: two places with a gap between are two pieces
  std::vector<int> gaps_before(static_cast<size_t>(path.cols()), 0);
  for (Eigen::Index k = 1; k < path.cols(); ++k)
    gaps_before[k] = gaps_before[k - 1] + (gap(options.gaps, k - 1) ? 1 : 0);
  for (size_t i = 1; i < out.arc.size(); ++i) {
    if (gaps_before[segments[i]] != gaps_before[segments[i - 1]]) continue;
    const Eigen::Vector3d step =
        printed.col(static_cast<Eigen::Index>(i)) - printed.col(static_cast<Eigen::Index>(i - 1));
    const double along = step.dot(0.5 * (tangents[i - 1] + tangents[i]));
    if (t[i] > t[i - 1]) out.speed.push_back(along / (t[i] - t[i - 1]));
    out.backtrack += std::max(0.0, out.arc[i - 1] - out.arc[i]);
  }

  // coverage: the path in short pieces, each printed when a point is near its middle
  const double reached = *std::max_element(out.arc.begin(), out.arc.end());
  if (printed.cols() >= 2) {
    const PolylineDistance points(printed);
    double covered = 0.0, covered_before_reached = 0.0;
    for (Eigen::Index k = 0; k + 1 < path.cols(); ++k) {
      const double segment = s[k + 1] - s[k];
      const int pieces = std::max(1, static_cast<int>(std::ceil(segment / options.coverage_step)));
      const double piece = segment / pieces;
      for (int j = 0; j < pieces; ++j) {
        const double f = (j + 0.5) / pieces;
        const Eigen::Vector3d c = path.col(k) + f * (path.col(k + 1) - path.col(k));
        if (points.nearest_vertex(c) > options.coverage_radius) continue;
        covered += piece;
        if (s[k] + f * segment <= reached) covered_before_reached += piece;
      }
    }
    out.coverage = covered / length;
    out.completion = covered_before_reached / length;
  }
  return out;
}

}  // namespace ppfc::app
