#include "metrics/skin_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "metrics/metrics.hpp"
#include "metrics/point_cloud.hpp"
#include "metrics/polyline_distance.hpp"
#include "ppfc/error.hpp"

namespace ppfc::app {

namespace {

void check_inputs(const IntendedPath& intended, double intended_width) {
  const auto n = [](Eigen::Index k) { return std::to_string(k); };
  if (intended.points.cols() < 2) {
    throw Error("skin metrics: the intended path needs at least 2 points, it has " +
                n(intended.points.cols()));
  }
  if (intended.normals.cols() != intended.points.cols()) {
    throw Error("skin metrics: " + n(intended.normals.cols()) + " intended normals for " +
                n(intended.points.cols()) + " intended points");
  }
  if (!(intended_width > 0)) {
    throw Error("skin metrics: the intended width must be > 0, it is " +
                std::to_string(intended_width));
  }
}

// the intended normal on segment k at its point c: linear between the
// segment's two normals, normalised
Eigen::Vector3d interpolated_normal(const IntendedPath& intended, Eigen::Index k,
                                    const Eigen::Vector3d& c) {
  const Eigen::Vector3d a = intended.points.col(k), ab = intended.points.col(k + 1) - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0 ? std::clamp(ab.dot(c - a) / len2, 0.0, 1.0) : 0.0;
  return ((1 - f) * intended.normals.col(k) + f * intended.normals.col(k + 1)).normalized();
}

// the intended polyline's closest point to p, and the intended normal there
struct IntendedPoint {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
};

IntendedPoint closest_intended(const PolylineDistance& polyline, const IntendedPath& intended,
                               const Eigen::Vector3d& p) {
  const PolylinePoint c = polyline.closest(p);
  return {c.point, interpolated_normal(intended, c.segment, c.point)};
}

// the same among the segments within kCorrespondence of arc of segment k
// (arc: the intended path's arc length at each point)
IntendedPoint closest_near(const IntendedPath& intended, const std::vector<double>& arc, int k,
                           const Eigen::Vector3d& p) {
  const int last = static_cast<int>(arc.size()) - 2;
  k = std::clamp(k, 0, last);
  const auto lo = std::lower_bound(arc.begin(), arc.end(), arc[k] - kCorrespondence);
  const auto hi = std::upper_bound(arc.begin(), arc.end(), arc[k + 1] + kCorrespondence);
  const int first = std::max(0, static_cast<int>(lo - arc.begin()) - 1);
  const int end = std::min(last, static_cast<int>(hi - arc.begin()));
  double best = INFINITY;
  IntendedPoint out{intended.points.col(k), intended.normals.col(k)};
  for (int j = first; j <= end; ++j) {
    const Eigen::Vector3d c =
        closest_on_segment(intended.points.col(j), intended.points.col(j + 1), p);
    const double d = (p - c).squaredNorm();
    if (d < best) {
      best = d;
      out = {c, interpolated_normal(intended, j, c)};
    }
  }
  return out;
}

// bead placement: |(I - n n^T)(p - c)|, the part of p - c along the skin
double bead_placement(const Eigen::Vector3d& p, const IntendedPoint& c) {
  const Eigen::Vector3d d = p - c.point;
  return (d - d.dot(c.normal) * c.normal).norm();
}

// true gap error: |gap - target|
double true_gap_error(double gap, double target_gap) { return std::abs(gap - target_gap); }

// true angle: between the nozzle axis and the inward intended normal -n
double true_angle(const Eigen::Vector3d& axis, const IntendedPoint& c) {
  const Eigen::Vector3d inward = -c.normal;
  return std::atan2(axis.cross(inward).norm(), axis.dot(inward));
}

// A capsule of the deposited bead: the union of the discs of radius
// r(s) = r0 + k s centred on the segment from a along u at arc s in [0, len]
// (len 0: one disc). q is in it when min over s of |q - c(s)| - r(s) <= 0.
// That is convex in s and stationary where (s - s0) / |q - c(s)| = k (s0 the
// projection of q, h its distance from the line): at s0 + h k / sqrt(1 - k^2),
// clamped to the segment. For |k| >= 1 the larger end's disc holds all the
// others, and the capsule is that disc.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero();
  double len = 0.0, r0 = 0.0, k = 0.0;
  double lean = 0.0;  // k / sqrt(1 - k^2)

  static Capsule disc(const Eigen::Vector3d& c, double r) {
    Capsule capsule;
    capsule.a = c;
    capsule.r0 = r;
    return capsule;
  }
  static Capsule segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r0, double r1) {
    const double len = (b - a).norm();
    const double k = len > 0 ? (r1 - r0) / len : INFINITY;
    if (!(std::abs(k) < 1)) return r1 > r0 ? disc(b, r1) : disc(a, r0);
    Capsule capsule;
    capsule.a = a;
    capsule.u = (b - a) / len;
    capsule.len = len;
    capsule.r0 = r0;
    capsule.k = k;
    capsule.lean = k / std::sqrt(1 - k * k);
    return capsule;
  }

  bool contains(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d aq = q - a;
    const double s0 = aq.dot(u);
    double s = s0;
    if (lean != 0) s += lean * std::sqrt(std::max(0.0, aq.squaredNorm() - s0 * s0));
    s = std::clamp(s, 0.0, len);
    const double r = r0 + k * s;
    return (aq - s * u).squaredNorm() <= r * r;
  }
};

using detail::Cloud;
using Tree = detail::CloudTree;

// the intended path's arc length at each of its points
std::vector<double> arc_lengths(const IntendedPath& intended) {
  std::vector<double> arc(static_cast<std::size_t>(intended.points.cols()), 0.0);
  for (std::size_t k = 1; k < arc.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    arc[k] = arc[k - 1] + (intended.points.col(i) - intended.points.col(i - 1)).norm();
  }
  return arc;
}

// an interval of the intended path's arc length (m)
struct ArcSpan {
  double lo = -INFINITY, hi = INFINITY;
  bool overlaps(const ArcSpan& o) const { return lo <= o.hi && hi >= o.lo; }
};

// the arc of the intended segment a sample was laid for (its segment, clamped
// to the path's), or the whole path for a sample that names none
ArcSpan laid_for(const BeadSample& s, const std::vector<double>& arc) {
  if (s.segment < 0) return {};
  const std::size_t k = std::min<std::size_t>(s.segment, arc.size() - 2);
  return {arc[k], arc[k + 1]};
}

// the scratch of the queries around one piece of the strip at a time: the
// vertices near it, the capsules they belong to (each once), and the capsule
// that covered the last sample (tried first: neighbouring samples share it)
struct FootprintQuery {
  ArcSpan window;  // of the intended stretch being sampled: capsules laid for it only
  std::vector<std::pair<unsigned, double>> near;
  std::vector<int> capsules;
  std::vector<int> listed;  // per capsule, the gather it was last listed in
  int gathers = 0;
  int last = -1;
};

// The deposited bead: its capsules (the segments between joined samples, and
// a disc for a sample joined to neither neighbour), and a kd-tree over the
// samples of nonzero width (the vertices) to find the capsules near a point.
class Footprint {
 public:
  // arc: the intended path's arc length at each point (arc_lengths)
  Footprint(const std::vector<BeadSample>& bead, double join_distance,
            const std::vector<double>& arc) {
    // the vertices: the samples of nonzero width; one is joined to the next
    // when they are consecutive in the bead and closer than join_distance
    std::vector<size_t> kept;
    for (size_t i = 0; i < bead.size(); ++i) {
      if (bead[i].width > 0) kept.push_back(i);
    }
    points_.resize(3, static_cast<Eigen::Index>(kept.size()));
    vertex_capsules_.assign(kept.size(), {-1, -1});
    double longest = 0.0;
    for (size_t v = 0; v < kept.size(); ++v) {
      const BeadSample& here = bead[kept[v]];
      points_.col(static_cast<Eigen::Index>(v)) = here.point;
      reach_ = std::max(reach_, 0.5 * here.width);
      const bool next = v + 1 < kept.size() && kept[v + 1] == kept[v] + 1;
      if (next && (bead[kept[v + 1]].point - here.point).norm() < join_distance) {
        const BeadSample& there = bead[kept[v + 1]];
        longest = std::max(longest, (there.point - here.point).norm());
        vertex_capsules_[v][1] = vertex_capsules_[v + 1][0] = static_cast<int>(capsules_.size());
        capsules_.push_back(
            Capsule::segment(here.point, there.point, 0.5 * here.width, 0.5 * there.width));
        const ArcSpan a = laid_for(here, arc), b = laid_for(there, arc);
        spans_.push_back({std::min(a.lo, b.lo), std::max(a.hi, b.hi)});
      } else if (vertex_capsules_[v][0] < 0) {
        vertex_capsules_[v][1] = static_cast<int>(capsules_.size());
        capsules_.push_back(Capsule::disc(here.point, 0.5 * here.width));
        spans_.push_back(laid_for(here, arc));
      }
    }
    // a point a capsule covers is within its largest radius of a point of its
    // axis, so within that plus half its length of one of its vertices
    reach_ += 0.5 * longest;
    if (empty()) return;
    cloud_.points = &points_;
    tree_ = std::make_unique<Tree>(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree_->buildIndex();
  }
  Footprint(const Footprint&) = delete;
  Footprint& operator=(const Footprint&) = delete;

  bool empty() const { return points_.cols() == 0; }
  double reach() const { return reach_; }

  // the capsules with a vertex within radius of p that were laid for
  // query.window, into query.capsules
  void gather(const Eigen::Vector3d& p, double radius, FootprintQuery& query) const {
    nanoflann::SearchParams params;
    params.sorted = false;
    tree_->radiusSearch(p.data(), radius * radius, query.near, params);
    query.listed.resize(capsules_.size(), -1);
    ++query.gathers;
    query.capsules.clear();
    for (const auto& [v, d2] : query.near) {
      for (int c : vertex_capsules_[v]) {
        if (c < 0 || query.listed[c] == query.gathers) continue;
        query.listed[c] = query.gathers;
        if (spans_[c].overlaps(query.window)) query.capsules.push_back(c);
      }
    }
    if (query.last >= 0 && !spans_[query.last].overlaps(query.window)) query.last = -1;
  }

  // whether q is covered: by the last sample's capsule, or one gathered
  bool covers(const Eigen::Vector3d& q, FootprintQuery& query) const {
    if (query.last >= 0 && capsules_[query.last].contains(q)) return true;
    for (int c : query.capsules) {
      if (capsules_[c].contains(q)) {
        query.last = c;
        return true;
      }
    }
    return false;
  }

 private:
  Eigen::Matrix3Xd points_;
  std::vector<Capsule> capsules_;
  std::vector<ArcSpan> spans_;  // per capsule, the arc of the segments it was laid for
  std::vector<std::array<int, 2>> vertex_capsules_;  // the capsules before and after a vertex
  double reach_ = 0.0;
  Cloud cloud_{nullptr};
  std::unique_ptr<Tree> tree_;
};

// the strip's lateral direction on a segment of direction u: normal x u
Eigen::Vector3d strip_lateral(const Eigen::Vector3d& normal, const Eigen::Vector3d& u,
                              Eigen::Index k) {
  const Eigen::Vector3d lateral = normal.cross(u);
  if (!(lateral.norm() > 1e-9)) {
    throw Error("skin metrics: the intended normal lies along the path on segment " +
                std::to_string(k));
  }
  return lateral.normalized();
}

SampleStats stats_scaled(std::vector<double> values, double scale) {
  for (double& v : values) v *= scale;
  return sample_stats(std::move(values));
}

}  // namespace

// bead on target: covered intended area / intended area, the intended strip
// sampled at equal areas (BeadOnTargetSampling)
double bead_on_target(const std::vector<BeadSample>& bead, const IntendedPath& intended,
                      double intended_width, const BeadOnTargetSampling& sampling) {
  check_inputs(intended, intended_width);
  if (!(sampling.step > 0) || sampling.lateral_bins < 1) {
    throw Error("skin metrics: bead_on_target needs a step > 0 and at least one lateral bin");
  }
  const std::vector<double> arc = arc_lengths(intended);
  const Footprint footprint(bead, sampling.join_distance, arc);
  if (footprint.empty()) return 0.0;
  const int bins = sampling.lateral_bins;
  // every bead vertex whose capsules can cover a lateral sample of a piece
  const double search = 0.5 * intended_width + footprint.reach();
  FootprintQuery query;

  double intended_area = 0.0, covered_area = 0.0;
  for (Eigen::Index k = 0; k + 1 < intended.points.cols(); ++k) {
    const Eigen::Vector3d a = intended.points.col(k), ab = intended.points.col(k + 1) - a;
    const double len = ab.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector3d u = ab / len;
    // (a length of a whole number of steps, to rounding, is that many pieces)
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / sampling.step - 1e-9)));
    const double piece_area = len / pieces * intended_width / bins;
    intended_area += len * intended_width;
    // the bead laid for this stretch: within kCorrespondence of arc of it
    query.window = {arc[k] - kCorrespondence, arc[k + 1] + kCorrespondence};
    for (int i = 0; i < pieces; ++i) {
      // the piece's midpoint, then the centres of the bins across the strip
      const Eigen::Vector3d p = a + (i + 0.5) / pieces * ab;
      const Eigen::Vector3d lateral = strip_lateral(interpolated_normal(intended, k, p), u, k);
      footprint.gather(p, search, query);
      if (query.capsules.empty()) continue;
      int covered = 0;
      for (int j = 0; j < bins; ++j) {
        const double offset = ((j + 0.5) / bins - 0.5) * intended_width;
        covered += footprint.covers(p + offset * lateral, query) ? 1 : 0;
      }
      covered_area += covered * piece_area;
    }
  }
  return intended_area > 0 ? covered_area / intended_area : 0.0;
}

SkinMetrics skin_metrics(const std::vector<BeadSample>& bead, const IntendedPath& intended,
                         double target_gap, double intended_width,
                         std::vector<SkinSample>* samples) {
  check_inputs(intended, intended_width);
  SkinMetrics m;
  if (bead.empty()) return m;

  // per sample, at the intended polyline's closest point (near its segment when it names one)
  const PolylineDistance polyline(intended.points);
  const std::vector<double> arc = arc_lengths(intended);
  std::vector<double> placement, gap_error, angle;
  for (const BeadSample& s : bead) {
    const IntendedPoint c = s.segment >= 0 ? closest_near(intended, arc, s.segment, s.point)
                                           : closest_intended(polyline, intended, s.point);
    placement.push_back(bead_placement(s.point, c));
    gap_error.push_back(true_gap_error(s.gap, target_gap));
    angle.push_back(true_angle(s.axis, c));
  }
  if (samples != nullptr) {
    samples->resize(bead.size());
    for (std::size_t i = 0; i < bead.size(); ++i) {
      (*samples)[i] = {placement[i] * 1e3, angle[i] * (180.0 / M_PI)};
    }
  }
  const SampleStats p = stats_scaled(std::move(placement), 1e3);
  const SampleStats g = stats_scaled(std::move(gap_error), 1e3);
  const SampleStats a = stats_scaled(std::move(angle), 180.0 / M_PI);
  m.bead_placement_rms_mm = p.rms;
  m.bead_placement_max_mm = p.max;
  m.true_gap_rms_error_mm = g.rms;
  m.true_gap_max_error_mm = g.max;
  m.true_angle_rms_deg = a.rms;
  m.true_angle_max_deg = a.max;
  m.bead_on_target = bead_on_target(bead, intended, intended_width);
  return m;
}

}  // namespace ppfc::app
