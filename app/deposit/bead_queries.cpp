// The deposited surface's queries: a ray's first crossing of the top, a
// point under it, a point's clearance (deposit/deposited_surface.hpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include "deposit/deposited_surface.hpp"

namespace ppfc::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The first root r in [0, length] of g(r) = a r^2 + b r + c at which g
// leaves the sign it has at 0 (>= 0: above), or -1: where it goes from
// above to below with g' < 0, or from below to above with g' > 0 (a double
// root only touches). The roots by the stable formula.
double first_crossing(double a, double b, double c, double length, bool above) {
  double roots[2];
  int n = 0;
  if (a == 0.0) {
    if (b != 0.0) roots[n++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return -1.0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q == 0.0) return -1.0;  // b = 0 and a double root at 0
    roots[n++] = q / a;
    roots[n++] = c / q;
    if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  }
  for (int k = 0; k < n; ++k) {
    const double r = roots[k];
    if (!(r >= 0.0 && r <= length)) continue;
    const double slope = 2.0 * a * r + b;
    if (above ? slope < 0.0 : slope > 0.0) return r;
  }
  return -1.0;
}

// the parameter interval of o + t d inside [lo, hi] on one axis, clipped
void clip(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) {
    if (o < lo || o > hi) t1 = -kInf;
    return;
  }
  double ta = (lo - o) / d, tb = (hi - o) / d;
  if (ta > tb) std::swap(ta, tb);
  t0 = std::max(t0, ta);
  t1 = std::min(t1, tb);
}

}  // namespace

std::optional<BeadHit> DepositedSurface::bead_ray(const Eigen::Vector3d& origin,
                                                  const Eigen::Vector3d& dir, double max_distance,
                                                  Top top) const noexcept {
  if (empty(top)) return std::nullopt;
  const Eigen::Vector3d o = grid_.to_local(origin), d = grid_.direction_to_local(dir);
  double t0 = 0.0, t1 = max_distance;
  const double span_x = (grid_.nx - 1) * grid_.spacing, span_y = (grid_.ny - 1) * grid_.spacing;
  clip(o.x(), d.x(), grid_.origin.x(), grid_.origin.x() + span_x, t0, t1);
  clip(o.y(), d.y(), grid_.origin.y(), grid_.origin.y() + span_y, t0, t1);
  clip(o.z(), d.z(), min_top_, max_top_, t0, t1);
  if (!(t0 <= t1)) return std::nullopt;
  return march(this->top(top), o, d, t0, t1);
}

namespace {

// The ray o + t d over cell (i, j) of `top` from t to t_exit, against the
// cell's bilinear top f = f00 + b u + c v + e u v: along the ray u and v are
// linear in t, so its height over the top is a quadratic in t. Where it
// crosses the top (leaving the side `above` says, which the first cell with
// a top sets), the crossing's distance and normal (local); a cell with a NaN
// corner has no top, and the side is set again after it.
struct CellTest {
  bool known = false, above = true;
  bool cross(const GridGeometry& g, const std::vector<double>& top, int i, int j,
             const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t, double t_exit,
             double& distance, Eigen::Vector3d& normal) {
    const std::size_t k = g.index(i, j);
    const double f00 = top[k], f10 = top[k + 1], f01 = top[k + g.nx], f11 = top[k + g.nx + 1];
    if (!std::isfinite(f00 + f10 + f01 + f11)) {
      known = false;
      return false;
    }
    const double h = g.spacing, du = d.x() / h, dv = d.y() / h;
    const double b = f10 - f00, c = f01 - f00, e = f11 - f10 - f01 + f00;
    const Eigen::Vector3d p = o + t * d;
    const double u0 = (p.x() - g.origin.x()) / h - i, v0 = (p.y() - g.origin.y()) / h - j;
    const double qa = -e * du * dv;
    const double qb = d.z() - b * du - c * dv - e * (u0 * dv + v0 * du);
    const double qc = p.z() - (f00 + b * u0 + c * v0 + e * u0 * v0);
    if (!known) {
      above = qc >= 0.0;
      known = true;
    }
    const double r = (qc >= 0.0) != above ? 0.0 : first_crossing(qa, qb, qc, t_exit - t, above);
    if (r < 0.0) return false;
    const double u = u0 + du * r, v = v0 + dv * r;
    distance = t + r;
    normal = Eigen::Vector3d(-(b + e * v) / h, -(c + e * u) / h, 1.0).normalized();
    return true;
  }
};

}  // namespace

// The cells o + t d passes over from t0 to t1 (a 2-D DDA), each tested for
// the ray's crossing of the top; the first crossing counts if it is on bead.
std::optional<BeadHit> DepositedSurface::march(const std::vector<double>& top,
                                               const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                               double t0, double t1) const noexcept {
  const double h = grid_.spacing;
  const Eigen::Vector3d start = o + t0 * d;
  int i =
      std::clamp(static_cast<int>(std::floor((start.x() - grid_.origin.x()) / h)), 0, grid_.nx - 2);
  int j =
      std::clamp(static_cast<int>(std::floor((start.y() - grid_.origin.y()) / h)), 0, grid_.ny - 2);
  const int si = d.x() > 0.0 ? 1 : -1, sj = d.y() > 0.0 ? 1 : -1;
  const auto boundary = [&](double p, double dp, int cell, double origin) {
    if (dp == 0.0) return kInf;
    const double edge = origin + (dp > 0.0 ? cell + 1 : cell) * h;
    return t0 + (edge - p) / dp;
  };
  double next_x = boundary(start.x(), d.x(), i, grid_.origin.x());
  double next_y = boundary(start.y(), d.y(), j, grid_.origin.y());
  const double step_x = d.x() == 0.0 ? kInf : h / std::abs(d.x());
  const double step_y = d.y() == 0.0 ? kInf : h / std::abs(d.y());
  CellTest test;
  double t = t0;
  for (;;) {
    const double t_exit = std::min({next_x, next_y, t1});
    double distance = 0.0;
    Eigen::Vector3d normal;
    if (test.cross(grid_, top, i, j, o, d, t, t_exit, distance, normal)) {
      if (!cell_has_bead(top, i, j)) return std::nullopt;  // bare skin first
      return BeadHit{distance, grid_.to_rest(o + distance * d), grid_.frame.linear() * normal};
    }
    if (t_exit >= t1) return std::nullopt;
    t = t_exit;
    if (next_x <= next_y) {
      i += si;
      next_x += step_x;
      if (i < 0 || i > grid_.nx - 2) return std::nullopt;
    } else {
      j += sj;
      next_y += step_y;
      if (j < 0 || j > grid_.ny - 2) return std::nullopt;
    }
  }
}

bool DepositedSurface::below_bead_top(const Eigen::Vector3d& p, Top top) const noexcept {
  if (empty(top)) return false;
  const std::vector<double>& heights = this->top(top);
  const Eigen::Vector3d q = grid_.to_local(p);
  GridCell cell;
  if (!grid_.locate(q.head<2>(), cell) || !cell_has_bead(heights, cell.i, cell.j)) return false;
  return q.z() < interpolate_cell(grid_, heights, cell);
}

double DepositedSurface::bead_clearance(const Eigen::Vector3d& p, double limit,
                                        Top top) const noexcept {
  if (empty(top) || !(limit > 0.0)) return std::max(limit, 0.0);
  const std::vector<double>& heights = this->top(top);
  const Eigen::Vector3d q = grid_.to_local(p);
  if (q.z() - max_top_ >= limit) return limit;
  const double h = grid_.spacing;
  const auto first = [&](double x, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((x - limit - origin) / h)), 0, n - 2);
  };
  const auto last = [&](double x, double origin, int n) {
    return std::clamp(static_cast<int>(std::floor((x + limit - origin) / h)), 0, n - 2);
  };
  // the blocks under the footprint: none with bead, or all far enough below
  const int i0 = first(q.x(), grid_.origin.x(), grid_.nx),
            i1 = last(q.x(), grid_.origin.x(), grid_.nx) + 1;
  const int j0 = first(q.y(), grid_.origin.y(), grid_.ny),
            j1 = last(q.y(), grid_.origin.y(), grid_.ny) + 1;
  double highest = -INFINITY;
  for (int bj = j0 / kBlock; bj <= j1 / kBlock; ++bj) {
    for (int bi = i0 / kBlock; bi <= i1 / kBlock; ++bi) {
      const std::size_t b = static_cast<std::size_t>(bj) * blocks_x_ + bi;
      if (block_bead_[b]) highest = std::max(highest, block_top_[b]);
    }
  }
  if (q.z() - highest >= limit) return limit;
  double best2 = limit * limit;
  // each cell's box: its square times its corners' height range holds its top
  for (int j = j0; j < j1; ++j) {
    const double y0 = grid_.origin.y() + j * h;
    const double dy = std::max({y0 - q.y(), 0.0, q.y() - y0 - h});
    for (int i = i0; i < i1; ++i) {
      if (!cell_has_bead(heights, i, j)) continue;
      const double x0 = grid_.origin.x() + i * h;
      const double dx = std::max({x0 - q.x(), 0.0, q.x() - x0 - h});
      const std::size_t k = grid_.index(i, j);
      const double a = heights[k], b = heights[k + 1], c = heights[k + grid_.nx],
                   d = heights[k + grid_.nx + 1];
      const double lo = std::min(std::min(a, b), std::min(c, d));
      const double hi = std::max(std::max(a, b), std::max(c, d));
      const double dz = std::max({lo - q.z(), 0.0, q.z() - hi});
      best2 = std::min(best2, dx * dx + dy * dy + dz * dz);
    }
  }
  return std::sqrt(best2);
}

}  // namespace ppfc::app
