#include "toolpath/turns.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace ppfc::app {
namespace {

constexpr double kShortSide = 1e-6;  // m

struct Corner {
  Eigen::Index vertex = 0;
  double turn = 0.0;  // signed, rad (positive: to the left)
  double cut = 0.0;   // back along each side, m
  double at = 0.0;    // arc length of the vertex along the curve, m
};

// the arc from a, leaving along the unit d_in, turning by `turn`
void append_arc(std::vector<Eigen::Vector2d>& out, const Eigen::Vector2d& a,
                const Eigen::Vector2d& d_in, double turn, double radius, double arc_step) {
  const Eigen::Vector2d left(-d_in.y(), d_in.x());
  const Eigen::Vector2d centre = a + (turn > 0.0 ? 1.0 : -1.0) * radius * left;
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(turn) * radius / arc_step)));
  const Eigen::Vector2d r0 = a - centre;
  for (int k = 0; k <= n; ++k) {
    const double phi = turn * k / n;
    out.push_back(centre + Eigen::Vector2d(std::cos(phi) * r0.x() - std::sin(phi) * r0.y(),
                                           std::sin(phi) * r0.x() + std::cos(phi) * r0.y()));
  }
}

// the corners of an open curve, their cut-backs fitted into the sides
std::vector<Corner> fitted_corners(const Polyline2& c, const std::vector<double>& s, double radius,
                                   double corner_angle, double max_deviation) {
  std::vector<Corner> corners;
  for (Eigen::Index i = 1; i + 1 < c.cols(); ++i) {
    // a side shorter than kShortSide has no direction worth a corner
    if (s[i] - s[i - 1] < kShortSide || s[i + 1] - s[i] < kShortSide) continue;
    const Eigen::Vector2d in = (c.col(i) - c.col(i - 1)).normalized();
    const Eigen::Vector2d out = (c.col(i + 1) - c.col(i)).normalized();
    const double turn = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    if (std::abs(turn) > corner_angle && std::abs(turn) < M_PI - 1e-6) {
      // the arc passes r (1 / cos(turn / 2) - 1) inside the vertex
      const double half = 0.5 * std::abs(turn);
      const double r = std::min(radius, max_deviation / (1.0 / std::cos(half) - 1.0));
      corners.push_back({i, turn, r * std::tan(half), s[i]});
    }
  }
  const std::size_t m = corners.size();
  std::vector<double> scale(m, 1.0);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double side = corners[k + 1].at - corners[k].at;
    const double need = corners[k].cut + corners[k + 1].cut;
    if (need > side) {
      scale[k] = std::min(scale[k], side / need);
      scale[k + 1] = std::min(scale[k + 1], side / need);
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    corners[k].cut *= scale[k];
    if (k == 0) corners[k].cut = std::min(corners[k].cut, corners[k].at);
    if (k + 1 == m) corners[k].cut = std::min(corners[k].cut, s.back() - corners[k].at);
  }
  return corners;
}

RoundedCurve round_open(const Polyline2& c, double radius, double corner_angle, double arc_step,
                        double max_deviation) {
  RoundedCurve out;
  out.min_radius = std::numeric_limits<double>::infinity();
  std::vector<double> s(static_cast<std::size_t>(c.cols()), 0.0);
  for (Eigen::Index i = 1; i < c.cols(); ++i) s[i] = s[i - 1] + (c.col(i) - c.col(i - 1)).norm();
  const std::vector<Corner> corners = fitted_corners(c, s, radius, corner_angle, max_deviation);
  out.corners = static_cast<int>(corners.size());
  // the curve again, each corner's stretch replaced by its arc
  std::vector<Eigen::Vector2d> pts;
  std::size_t next = 0;
  double skip_until = -1.0;
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    if (next < corners.size() && corners[next].vertex == i) {
      const Corner& k = corners[next++];
      const Eigen::Vector2d d_in = (c.col(i) - c.col(i - 1)).normalized();
      const double r = k.cut / std::tan(0.5 * std::abs(k.turn));
      out.min_radius = std::min(out.min_radius, r);
      if (r < 1e-5)
        std::fprintf(stderr,
                     "DBG corner at %ld of %ld turn %g cut %g at %g total %g p %g %g prev %g %g "
                     "next %g %g\n",
                     (long)i, (long)c.cols(), k.turn, k.cut, k.at, s.back(), c(0, i) * 1e3,
                     c(1, i) * 1e3, c(0, i - 1) * 1e3, c(1, i - 1) * 1e3, c(0, i + 1) * 1e3,
                     c(1, i + 1) * 1e3);
      append_arc(pts, c.col(i) - k.cut * d_in, d_in, k.turn, r, arc_step);
      skip_until = k.at + k.cut;
      continue;
    }
    const bool cut_by_next = next < corners.size() && s[i] >= corners[next].at - corners[next].cut;
    if (s[i] <= skip_until || cut_by_next) continue;
    pts.push_back(c.col(i));
  }
  out.curve.resize(2, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) out.curve.col(static_cast<Eigen::Index>(i)) = pts[i];
  return out;
}

}  // namespace

RoundedCurve round_corners(const Polyline2& curve, bool closed, double radius, double corner_angle,
                           double arc_step, double max_deviation) {
  const Eigen::Index n = curve.cols();
  if (n < 3) return {curve, std::numeric_limits<double>::infinity(), 0};
  if (!closed) return round_open(curve, radius, corner_angle, arc_step, max_deviation);
  // a loop opened at a vertex midway along its longest side between corners,
  // so that no corner is an end
  std::vector<double> s(static_cast<std::size_t>(n) + 1, 0.0);
  for (Eigen::Index i = 1; i <= n; ++i)
    s[i] = s[i - 1] + (curve.col(i % n) - curve.col(i - 1)).norm();
  std::vector<Eigen::Index> corners;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d in = (curve.col(i) - curve.col((i + n - 1) % n)).normalized();
    const Eigen::Vector2d out = (curve.col((i + 1) % n) - curve.col(i)).normalized();
    if (std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out))) > corner_angle)
      corners.push_back(i);
  }
  if (corners.empty()) return {curve, std::numeric_limits<double>::infinity(), 0};
  double best_gap = -1.0, middle = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const double from = s[corners[k]];
    const double gap =
        k + 1 < corners.size() ? s[corners[k + 1]] - from : s[n] - from + s[corners[0]];
    if (gap > best_gap) {
      best_gap = gap;
      middle = std::fmod(from + 0.5 * gap, s[n]);
    }
  }
  Eigen::Index start = 0;
  while (start + 1 < n && s[start + 1] <= middle) ++start;
  Polyline2 open(2, n + 1);
  for (Eigen::Index k = 0; k <= n; ++k) open.col(k) = curve.col((start + k) % n);
  RoundedCurve out = round_open(open, radius, corner_angle, arc_step, max_deviation);
  out.curve.conservativeResize(2, out.curve.cols() - 1);  // the start again
  return out;
}

}  // namespace ppfc::app
