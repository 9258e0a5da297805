// One control step's deposit into the field (deposit/deposited_surface.hpp):
// the nodes the step's band may fill, the half-width that places the step's
// volume, and the fill.

#include <algorithm>
#include <array>
#include <cmath>

#include "deposit/deposited_surface.hpp"

namespace ppfc::app {

namespace {

// the part of a unit tent of half-width w centred at 0 that lies below u
double tent_below(double u, double w) {
  const double t = std::clamp(u / w, -1.0, 1.0);
  return t < 0.0 ? 0.5 * (1.0 + t) * (1.0 + t) : 1.0 - 0.5 * (1.0 - t) * (1.0 - t);
}

// The x range of row y inside the convex polygon `corners` (in order), as
// node columns clipped to the grid; false when the row misses it
bool row_span(const GridGeometry& g, const std::array<Eigen::Vector2d, 4>& corners, double y,
              int& i0, int& i1) {
  double lo = INFINITY, hi = -INFINITY;
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d& p = corners[c];
    const Eigen::Vector2d& q = corners[(c + 1) % 4];
    if ((p.y() - y) * (q.y() - y) > 0.0) continue;  // the edge is all above or all below
    const double x =
        p.y() == q.y() ? p.x() : p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
    lo = std::min({lo, x, p.y() == q.y() ? q.x() : x});
    hi = std::max({hi, x, p.y() == q.y() ? q.x() : x});
  }
  if (!(lo <= hi)) return false;
  i0 = std::max(0, static_cast<int>(std::ceil((lo - g.origin.x()) / g.spacing)));
  i1 = std::min(g.nx - 1, static_cast<int>(std::floor((hi - g.origin.x()) / g.spacing)));
  return i0 <= i1;
}

}  // namespace

// The nodes the segment a-b (seen down z) may fill with a band of
// half-width up to `reach`: for each, where along the path it lies (s) and
// how far beside it (lat); its share of the step (phi: the part of a tent
// kTent spacings either side of s that the segment covers, so that a line's
// steps give every node beside it a share of 1 in all, and the shares vary
// smoothly over the grid whatever the path's direction); the nozzle's plane
// over it (the plane through the segment's point at s, square to the axis
// there, both interpolated along the segment); the room from the layer's
// surface to the plane (R) and from the top to the plane (C). As the band's
// half-width x grows, the band covers (x - |lat|) / spacing + 1/2 of the
// cell across the path (clamped to [0, 1]), so the node gains
// phi R (x - x0) / spacing from x0 = |lat| - spacing / 2, up to min(phi R, C).
// Footprint::full_band: the same nodes, each with phi 1 (filled to the
// plane). Footprint::disc (a nozzle that hardly moved): the nodes within
// reach of b, lat their distance from it, phi 1. Returns how many
// candidates it found; room_ sums their caps.
int DepositedSurface::gather(long segment, double reach, Footprint footprint) noexcept {
  const bool disc = footprint == Footprint::disc;
  const StrokeTips::Tip& a = tips_.at(segment - 1);
  const StrokeTips::Tip& b = tips_.at(segment);
  room_ = 0.0;
  const double h = grid_.spacing;
  const Eigen::Vector2d pa = a.point.head<2>(), pb = b.point.head<2>(), ab = pb - pa;
  const double length = ab.norm();
  if (!disc && !(length > 1e-9 * h)) return 0;  // the nozzle did not move: nothing is swept
  const Eigen::Vector2d along = disc ? Eigen::Vector2d::UnitX() : Eigen::Vector2d(ab / length);
  const Eigen::Vector2d across(-along.y(), along.x());
  // the footprint: the band's rectangle with the tents' ends, or the disc's square
  const double back = disc ? reach : kTent * h, ahead = disc ? reach : length + kTent * h;
  const Eigen::Vector2d from = disc ? pb : pa;
  const std::array<Eigen::Vector2d, 4> corners = {
      from - back * along - reach * across, from + ahead * along - reach * across,
      from + ahead * along + reach * across, from - back * along + reach * across};
  double y_lo = INFINITY, y_hi = -INFINITY;
  for (const Eigen::Vector2d& c : corners) {
    y_lo = std::min(y_lo, c.y());
    y_hi = std::max(y_hi, c.y());
  }
  const int j0 = std::max(0, static_cast<int>(std::ceil((y_lo - grid_.origin.y()) / h)));
  const int j1 =
      std::min(grid_.ny - 1, static_cast<int>(std::floor((y_hi - grid_.origin.y()) / h)));
  int n = 0;
  for (int j = j0; j <= j1; ++j) {
    int i0 = 0, i1 = -1;
    if (!row_span(grid_, corners, grid_.origin.y() + j * h, i0, i1)) continue;
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d node = grid_.node(i, j), q = node - pa;
      const double s = disc ? length : q.dot(along);
      const double lat = disc ? (node - pb).norm() : std::abs(q.dot(across));
      const double share = tent_below(s, kTent * h) - tent_below(s - length, kTent * h);
      const double phi = footprint == Footprint::shares ? share : 1.0;
      if (!(disc || share > 0.0) || lat > reach) continue;
      // the nozzle's plane as it passed over the node (disc: the tip's)
      const StrokeTips::Tip t = disc ? b : tips_.at_arc(a.arc + s, segment);
      const double level = t.point.z() - (t.axis.x() * (node.x() - t.point.x()) +
                                          t.axis.y() * (node.y() - t.point.y())) /
                                             t.axis.z();
      const std::size_t k = grid_.index(i, j);
      const double room = level - below_[k], cap = std::min(phi * room, level - top_[k]);
      if (!(room > 0.0 && cap > 0.0)) continue;  // full, or no skin here
      candidates_[n++] = {k, block_of(i, j), lat - 0.5 * h, phi * room / h, cap};
      room_ += cap;
    }
  }
  return n;
}

// The half-width x in [-spacing / 2, reach + spacing / 2] at which the
// candidates' gains sum to `needed` (m of thickness; the far end when they
// cannot). The sum F(x) is piecewise linear, its slope changing at each
// candidate's x0 (by +slope) and where it reaches its cap (by -slope): over
// kBuckets classes of x each change is added to its class, which gives F at
// every class's edge exactly; inside the class where F reaches `needed`, the
// changes there are sorted and walked.
double DepositedSurface::half_width_for(double needed, double reach, int n) noexcept {
  const double e0 = -0.5 * grid_.spacing, width = (reach + 0.5 * grid_.spacing - e0) / kBuckets;
  const auto bucket = [&](double x) {
    return std::clamp(static_cast<int>((x - e0) / width), 0, kBuckets - 1);
  };
  slope_change_.fill(0.0);
  offset_.fill(0.0);
  const auto add = [&](double x, double change) {
    const int m = bucket(x);
    slope_change_[m] += change;
    offset_[m] += change * (e0 + (m + 1) * width - x);  // its share of F at the class's end
  };
  for (int c = 0; c < n; ++c) {
    const Candidate& k = candidates_[c];
    add(k.x0, k.slope);
    add(k.x0 + k.cap / k.slope, -k.slope);
  }
  double f = 0.0, slope = 0.0;
  int crossing = -1;
  for (int m = 0; m < kBuckets; ++m) {
    const double next = f + slope * width + offset_[m];
    if (next >= needed) {
      crossing = m;
      break;
    }
    f = next;
    slope += slope_change_[m];
  }
  if (crossing < 0) return reach + 0.5 * grid_.spacing;
  // inside the class: its changes in order
  int changes = 0;
  for (int c = 0; c < n; ++c) {
    const Candidate& k = candidates_[c];
    const double end = k.x0 + k.cap / k.slope;
    if (bucket(k.x0) == crossing) breakpoints_[changes++] = {k.x0, k.slope};
    if (bucket(end) == crossing) breakpoints_[changes++] = {end, -k.slope};
  }
  std::sort(breakpoints_.begin(), breakpoints_.begin() + changes);
  double x = e0 + crossing * width;
  for (int b = 0; b < changes; ++b) {
    const auto [at, change] = breakpoints_[b];
    const double there = f + slope * (at - x);
    if (there >= needed && slope > 0.0) return x + (needed - f) / slope;
    f = there;
    x = at;
    slope += change;
  }
  return slope > 0.0 ? x + (needed - f) / slope : x;
}

// every candidate's gain at half-width x; returns m of thickness added
double DepositedSurface::apply(double x, int n) noexcept {
  double placed = 0.0;
  for (int c = 0; c < n; ++c) {
    const Candidate& k = candidates_[c];
    const double add = std::min(k.cap, k.slope * std::max(0.0, x - k.x0));
    if (add <= 0.0) continue;
    bead_[k.node] += add;
    top_[k.node] += add;
    max_top_ = std::max(max_top_, top_[k.node]);
    raise_block(k.block, top_[k.node]);
    placed += add;
  }
  return placed;
}

// Lays segment i of the stroke (from tip i - 1 to tip i) with the volume
// delivered over it and what waits: the band with its shares, near the last
// bead's edge first and as far as the widest if there is not room; where the
// shares leave too little (the nozzle lays over its own bead, or the floor
// drops from under the shares) the band filled to the nozzle's plane; round
// the tip if that has none either. What finds no room waits. Returns the
// volume laid (m^3).
double DepositedSurface::lay_segment(long i) noexcept {
  tips_.laid(i);
  carry_ += tips_.at(i).volume;
  if (carry_ <= 0.0) return 0.0;
  const double widest = 0.5 * config_.widest_bead, area = grid_.node_area();
  double reach = last_half_width_ > 0.0
                     ? std::min(widest, 1.25 * last_half_width_ + 2.0 * grid_.spacing)
                     : widest;
  Footprint footprint = Footprint::shares;
  int n = gather(i, reach, footprint);
  if (room_ * area < carry_ && reach < widest) {
    reach = widest;
    n = gather(i, reach, footprint);
  }
  Footprint best = footprint;
  double most = room_;
  for (Footprint next : {Footprint::full_band, Footprint::disc}) {
    if (room_ * area >= carry_) break;
    footprint = next;
    n = gather(i, reach, footprint);
    if (room_ > most) {
      most = room_;
      best = footprint;
    }
  }
  if (footprint != best) {
    footprint = best;
    n = gather(i, reach, footprint);
  }
  if (n == 0) return 0.0;
  const double x = half_width_for(carry_ / area, reach, n);
  double placed = apply(x, n) * area;
  if (placed >= carry_ * (1.0 - 1e-9)) placed = carry_;  // all of it, up to rounding
  volume_ += placed;
  carry_ = placed == carry_ ? 0.0 : carry_ - placed;
  if (footprint != Footprint::disc) last_half_width_ = std::max(0.0, x);
  return placed;
}

double DepositedSurface::lay_stroke() noexcept {
  double placed = 0.0;
  for (long i = tips_.next_segment(); i < tips_.end(); ++i) placed += lay_segment(i);
  return placed;
}

DepositStep DepositedSurface::deposit(const Eigen::Vector3d& tip, const Eigen::Vector3d& axis,
                                      double volume) noexcept {
  DepositStep step;
  const double delivered = std::isfinite(volume) && volume > 0.0 ? volume : 0.0;
  const Eigen::Vector3d point = grid_.to_local(tip), down = grid_.direction_to_local(axis);
  const bool flattens = point.allFinite() && down.allFinite() && down.z() <= -config_.min_axis_down;
  // no plane to flatten a bead, or a jump longer than the widest bead: the
  // line so far is laid and the next starts afresh
  if (!tips_.empty() &&
      (!flattens || (point - tips_.last().point).head<2>().norm() > config_.widest_bead)) {
    step.placed = lay_stroke();
    tips_.clear();
  }
  if (!flattens || tips_.empty()) {
    carry_ += delivered;  // it waits for a segment to lay it along
    if (flattens) tips_.push(point, down, 0.0);
    return step;
  }
  // a nozzle standing still for longer than the history holds: lay the oldest
  while (tips_.full() && tips_.next_segment() < tips_.end()) {
    step.placed += lay_segment(tips_.next_segment());
    tips_.forget(kTent * grid_.spacing);
  }
  tips_.push(point, down, delivered);
  // every segment the nozzle has gone a tent's half-width past
  const double lead = kTent * grid_.spacing;
  while (tips_.next_segment() < tips_.end() &&
         tips_.at(tips_.next_segment()).arc + lead <= tips_.last().arc) {
    step.placed += lay_segment(tips_.next_segment());
  }
  tips_.forget(lead);
  step.half_width = last_half_width_;
  return step;
}

}  // namespace ppfc::app
