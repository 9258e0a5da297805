#include "run/region_outputs.hpp"

#include <cmath>
#include <limits>

#include "metrics/print_region.hpp"
#include "surface/skin.hpp"
#include "toolpath/region_metrics.hpp"

namespace ppfc::app {

namespace {

constexpr double kSample = 0.05e-3;      // m, the coverage's grid
constexpr double kJoin = 1e-3;           // m: deposit points farther apart are two beads
constexpr double kOnLine = 0.1;          // of the spacing: a segment this near a line is on it
constexpr double kEdgeSpacing = 0.2e-3;  // m, region.csv's points

void sequence_metrics(const World& w, const std::vector<TraceRow>& trace, RunMetrics& m) {
  m.pieces = w.region ? w.region->pieces() : 1;
  m.travel_mm = 0.0;
  double first = std::numeric_limits<double>::quiet_NaN(), last = first;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const TraceRow& r = trace[i];
    if (r.extruding) {
      if (std::isnan(first)) first = r.t;
      last = r.t;
    }
    if (i > 0 && r.status.kind == StepKind::travel &&
        trace[i - 1].status.kind == StepKind::travel) {
      m.travel_mm += (r.p - trace[i - 1].p).norm() * 1e3;
    }
  }
  m.print_time_s = std::isnan(first) ? 0.0 : last - first;
}

// the planar distance from p to a polyline (closed: its last point joins its first)
double distance_to(const Polyline2& line, bool closed, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Index n = line.cols(), edges = closed ? n : n - 1;
  for (Eigen::Index i = 0; i < edges; ++i) {
    const Eigen::Vector2d a = line.col(i), ab = line.col((i + 1) % n) - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * ab - p).norm());
  }
  return best;
}

// an infill line: its group (0 the rings, 1 the zigzag's lines) and index
struct LineOf {
  int group = -1, line = -1;
};

// the line each segment of World::path lies on, from the plan
std::vector<LineOf> segment_lines(const RegionPlan& r, int segments) {
  std::vector<LineOf> out(static_cast<std::size_t>(segments));
  const double near = kOnLine * r.line_spacing;
  for (int k = 0; k < segments; ++k) {
    const int i = r.piece_of_segment(k), j = k - r.first_point[i];
    const Eigen::Matrix3Xd& p = r.toolpath.pieces[i].points;
    if (j + 1 >= p.cols()) continue;  // a link
    const Eigen::Vector2d mid = 0.5 * (p.col(j) + p.col(j + 1)).head<2>();
    const auto search = [&](const std::vector<std::vector<Polyline2>>& lines, bool closed,
                            int group) {
      for (std::size_t l = 0; l < lines.size(); ++l) {
        for (const Polyline2& piece : lines[l]) {
          if (distance_to(piece, closed, mid) < near) {
            out[k] = {group, static_cast<int>(l)};
            return;
          }
        }
      }
    };
    search(r.levels.rings, true, 0);
    if (out[k].group < 0) search(r.levels.zigzag, false, 1);
  }
  return out;
}

// the deposit points in the chart's frame, as bead lines (a jump or no bead splits them)
std::vector<BeadLine> bead_lines(const std::vector<BeadSample>& bead,
                                 const Eigen::Isometry3d& to_chart) {
  std::vector<BeadLine> out;
  bool open = false;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> widths;
  const auto flush = [&] {
    if (!points.empty()) {
      BeadLine b{Eigen::Matrix3Xd(3, static_cast<Eigen::Index>(points.size())), widths};
      for (std::size_t i = 0; i < points.size(); ++i) b.points.col(i) = points[i];
      out.push_back(std::move(b));
    }
    points.clear();
    widths.clear();
  };
  for (const BeadSample& s : bead) {
    const Eigen::Vector3d p = to_chart * s.point;
    if (s.width <= 0.0 || (open && (p - points.back()).norm() > kJoin)) {
      flush();
      open = false;
    }
    if (s.width <= 0.0) continue;
    points.push_back(p);
    widths.push_back(s.width);
    open = true;
  }
  flush();
  return out;
}

// each infill line's deposit points (group 0 the rings, 1 the zigzag), split where they jump
std::vector<std::vector<std::vector<Eigen::Matrix3Xd>>> printed_lines(
    const RegionPlan& r, const std::vector<LineOf>& on, const std::vector<BeadSample>& bead,
    const Eigen::Isometry3d& to_chart) {
  std::vector<std::vector<std::vector<std::vector<Eigen::Vector3d>>>> runs(2);
  runs[0].resize(r.levels.rings.size());
  runs[1].resize(r.levels.zigzag.size());
  for (const BeadSample& s : bead) {
    if (s.segment < 0 || s.segment >= static_cast<int>(on.size()) || s.width <= 0.0) continue;
    const LineOf l = on[s.segment];
    if (l.group < 0) continue;
    auto& line = runs[l.group][l.line];
    const Eigen::Vector3d p = to_chart * s.point;
    if (line.empty() || (p - line.back().back()).norm() > kJoin) line.emplace_back();
    line.back().push_back(p);
  }
  std::vector<std::vector<std::vector<Eigen::Matrix3Xd>>> out(2);
  for (int g = 0; g < 2; ++g) {
    for (const auto& line : runs[g]) {
      out[g].emplace_back();
      for (const auto& run : line) {
        if (run.size() < 2) continue;
        Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(run.size()));
        for (std::size_t i = 0; i < run.size(); ++i) m.col(i) = run[i];
        out[g].back().push_back(m);
      }
    }
  }
  return out;
}

// a perfect controller's bead, piece by piece: the achievable tool path
// lowered by h_d along the plan's normals, taken from the skin as the robot
// sees it (World::robot_view; the identity without robot errors) onto the
// true skin, chart frame
std::vector<Eigen::Matrix3Xd> achievable_beads(const World& w, const Eigen::Isometry3d& to_chart) {
  const RegionPlan& r = *w.region;
  const double target = w.config.layer_height.target;
  std::vector<Eigen::Matrix3Xd> out;
  for (int i = 0; i < r.pieces(); ++i) {
    const int first = r.first_point[i], n = r.paths[i].size();
    const Eigen::Matrix3Xd on_skin = w.achievable_tool_path.middleCols(first, n) +
                                     target * w.path.normals().middleCols(first, n);
    out.push_back(to_chart * (w.robot_view.inverse() * on_skin));
  }
  return out;
}

void spacing_metrics(const World& w, const SkinChart& chart, const std::vector<BeadSample>& bead,
                     const Eigen::Isometry3d& to_chart, RunMetrics& m) {
  const RegionPlan& r = *w.region;
  const auto on = segment_lines(r, w.path.segment_count());
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (const auto& group : printed_lines(r, on, bead, to_chart)) {
    const LineSpacing s = line_spacing(group, chart, r.line_spacing, r.line_spacing);
    sum += s.mean * s.samples;
    sum2 += s.rms_error * s.rms_error * s.samples;
    n += s.samples;
  }
  m.line_spacing_mean_mm = n > 0 ? sum / n * 1e3 : std::nan("");
  m.line_spacing_rms_error_mm = n > 0 ? std::sqrt(sum2 / n) * 1e3 : std::nan("");
}

}  // namespace

std::vector<char> link_segments(const World& w) {
  std::vector<char> out;
  if (!w.region) return out;
  out.assign(static_cast<std::size_t>(w.path.segment_count()), 0);
  for (int k = 0; k < w.path.segment_count(); ++k) out[k] = w.region->is_link(k) ? 1 : 0;
  return out;
}

void region_metrics(const World& w, const std::vector<TraceRow>& trace,
                    const std::vector<BeadSample>& bead, RunMetrics& m) {
  sequence_metrics(w, trace, m);
  clear_region_metrics(m);
  if (!w.region || !w.region->region) return;
  const RegionPlan& r = *w.region;
  const Eigen::Isometry3d frame = skin_pose(w.scenario.skin);
  const SkinChart chart(*w.truth, frame);
  const Eigen::Isometry3d to_chart = frame.inverse();
  const std::vector<BeadLine> lines = bead_lines(bead, to_chart);
  const Coverage c = bead_coverage(*r.region, lines, chart, kSample);
  m.region_coverage = c.coverage;
  m.overfill_fraction = c.overfill_fraction;
  const Coverage floor =
      bead_coverage(*r.region, achievable_beads(w, to_chart), chart, w.config.bead_width, kSample);
  m.region_coverage_floor = floor.coverage;
  m.overfill_floor = floor.overfill_fraction;
  // a wound: the bead against the true wound, wherever the planner found it
  if (r.exact_region) {
    const Coverage wound = bead_coverage(*r.exact_region, lines, chart, kSample);
    m.wound_coverage = wound.coverage;
    m.wound_overfill_fraction = wound.overfill_fraction;
  }
  spacing_metrics(w, chart, bead, to_chart, m);
  m.region_area_mm2 = r.measure.area * 1e6;
  m.region_perimeter_mm = r.measure.perimeter * 1e3;
  m.region_edge_rms_mm = r.exact_region ? r.edge_rms * 1e3 : std::nan("");
}

void add_pieces(const World& w, RunSetup& setup) {
  if (!w.region) return;
  const RegionPlan& r = *w.region;
  if (r.region) {
    const Eigen::Isometry3d frame = skin_pose(w.scenario.skin);
    const SkinChart chart(*w.truth, frame);
    for (const Eigen::Matrix3Xd& loop : region_edge_on_skin(*r.region, chart, kEdgeSpacing)) {
      setup.region_edge.push_back(frame * loop);
    }
  }
  const char* const kinds[] = {"perimeter", "infill", "gcode"};
  for (int i = 0; i < r.pieces(); ++i) {
    const ToolpathPiece& piece = r.toolpath.pieces[i];
    setup.pieces.push_back(
        {r.first_point[i], r.paths[i].size(), kinds[static_cast<int>(piece.kind)], piece.closed});
  }
}

}  // namespace ppfc::app
