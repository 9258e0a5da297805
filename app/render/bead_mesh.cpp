#include "render/bead_mesh.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "render/image.hpp"

namespace ppfc::app {

namespace {

constexpr double kBeadStep = 0.3e-3, kBeadGap = 5e-3;  // m
constexpr int S = BeadMeshes::kSides;

// a ring's frame: its tangent t and two unit vectors across it
struct Ring {
  Eigen::Vector3d centre, t, u, v;
  double colour;
};

Ring make_ring(const Eigen::Vector3d& centre, Eigen::Vector3d t, double colour) {
  t = t.norm() > 0 ? Eigen::Vector3d(t.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d ref =
      std::abs(t.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = t.cross(ref).normalized();
  return {centre, t, u, t.cross(u), colour};
}

// a chunk's tube: its vertices (a position, a normal and a colour x each)
// and its triangles
struct TubeWriter {
  double radius;
  std::vector<Eigen::Vector3f> position, normal;
  std::vector<float> colour;
  std::vector<int> index;

  int vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double x) {
    position.push_back(p.cast<float>());
    normal.push_back(n.cast<float>());
    colour.push_back(static_cast<float>(x));
    return static_cast<int>(position.size()) - 1;
  }
  void triangle(int a, int b, int c) { index.insert(index.end(), {a, b, c}); }
  // S vertices around ring r, moved along its tangent by shift and scaled by
  // shrink (a cap's) radii, their normals tilted by tilt towards the tangent
  int ring(const Ring& r, double shift, double shrink, double tilt) {
    const int first = static_cast<int>(position.size());
    for (int s = 0; s < S; ++s) {
      const double a = 2.0 * M_PI * s / S;
      const Eigen::Vector3d out = std::cos(a) * r.u + std::sin(a) * r.v;
      vertex(r.centre + shift * radius * r.t + shrink * radius * out,
             (std::cos(tilt) * out + std::sin(tilt) * r.t).normalized(), r.colour);
    }
    return first;
  }
  // the quads between two rings of S vertices (b along the tangent from a),
  // counter-clockwise seen from outside
  void join(int a, int b) {
    for (int s = 0; s < S; ++s) {
      const int s1 = (s + 1) % S;
      triangle(a + s, a + s1, b + s1);
      triangle(a + s, b + s1, b + s);
    }
  }
  // a hemisphere over ring r's end: behind it (start) or beyond it
  void cap(const Ring& r, int ring_vertices, bool start) {
    const double side = start ? -1.0 : 1.0;
    const int middle = ring(r, side * M_SQRT1_2, M_SQRT1_2, side * M_PI / 4);
    const int tip = vertex(r.centre + side * radius * r.t, side * r.t, r.colour);
    if (start) {
      join(middle, ring_vertices);
      for (int s = 0; s < S; ++s) triangle(tip, middle + (s + 1) % S, middle + s);
    } else {
      join(ring_vertices, middle);
      for (int s = 0; s < S; ++s) triangle(tip, middle + s, middle + (s + 1) % S);
    }
  }
};

bool same(const BeadSegment& a, const BeadSegment& b) {
  return a.a == b.a && a.b == b.b && a.colour == b.colour && a.joined == b.joined;
}

}  // namespace

std::vector<BeadSegment> bead_segments(const std::vector<DepositPoint>& deposit, std::size_t count,
                                       double target_mm, double scale_mm) {
  std::vector<BeadSegment> out;
  count = std::min(count, deposit.size());
  std::size_t end = 0;  // the last segment's end point
  for (std::size_t i = 0, j = 1; j < count; i = j++) {
    if ((deposit[j].point - deposit[i].point).norm() > kBeadGap) continue;  // a gap in the bead
    double gap_sum = deposit[i].gap + deposit[j].gap;
    while (j + 1 < count && (deposit[j].point - deposit[i].point).norm() < kBeadStep &&
           (deposit[j + 1].point - deposit[j].point).norm() <= kBeadGap) {
      gap_sum += deposit[++j].gap;
    }
    const double gap_mm = gap_sum / static_cast<double>(j - i + 1) * 1e3;
    out.push_back({deposit[i].point, deposit[j].point, 0.5 + 0.5 * (gap_mm - target_mm) / scale_mm,
                   !out.empty() && end == i});
    end = j;
  }
  return out;
}

BeadMeshes::~BeadMeshes() {
  for (const Chunk& chunk : chunks_) {
    if (chunk.list != 0) glDeleteLists(chunk.list, 1);
  }
}

void BeadMeshes::set(const std::vector<BeadSegment>& segments, double radius) {
  const bool resized = radius != radius_;
  radius_ = radius;
  const std::size_t n = segments.size();
  chunks_.resize(std::max(chunks_.size(), (n + kChunkSegments - 1) / kChunkSegments));
  for (std::size_t c = 0; c < chunks_.size(); ++c) {
    Chunk& chunk = chunks_[c];
    // a chunk's tube depends on its segments and its neighbours' (the rings
    // where it joins them)
    const std::size_t from = c * kChunkSegments;
    const std::size_t to = std::min(n, from + kChunkSegments);
    std::vector<BeadSegment> held;
    const bool before = from > 0 && from < n, after = from < n && to < n;
    if (from < n) {
      if (before) held.push_back(segments[from - 1]);
      held.insert(held.end(), segments.begin() + static_cast<std::ptrdiff_t>(from),
                  segments.begin() + static_cast<std::ptrdiff_t>(to));
      if (after) held.push_back(segments[to]);
    }
    const bool changed = resized || before != chunk.before || after != chunk.after ||
                         held.size() != chunk.segments.size() ||
                         !std::equal(held.begin(), held.end(), chunk.segments.begin(), same);
    if (!changed) continue;
    chunk.segments = std::move(held);
    chunk.before = before;
    chunk.after = after;
    chunk.dirty = true;
  }
}

// the tube through the chunk's own segments: a ring at each end of a piece
// and where two segments meet (their mean colour, along their mean
// direction), a cap where a piece starts or ends; where the bead goes on
// into the chunk before or after, the ring is the one that chunk has there.
// Its display list: the triangles with a colour (ambient and diffuse, which
// MuJoCo's renderer has track the current colour) and a normal per vertex.
void BeadMeshes::compile(Chunk& chunk) const {
  TubeWriter w{radius_, {}, {}, {}, {}};
  const std::vector<BeadSegment>& s = chunk.segments;
  const std::size_t own_begin = chunk.before ? 1 : 0;
  const std::size_t own_end = s.size() - (chunk.after ? 1 : 0);
  int ring_vertices = -1;  // the ring the next segment starts from
  double colour_sum = 0.0;
  for (std::size_t i = own_begin; i < own_end; ++i) {
    const BeadSegment& seg = s[i];
    colour_sum += seg.colour;
    const BeadSegment* before = i > 0 && seg.joined ? &s[i - 1] : nullptr;
    const BeadSegment* after = i + 1 < s.size() && s[i + 1].joined ? &s[i + 1] : nullptr;
    if (ring_vertices < 0) {
      const Ring r = before
                         ? make_ring(seg.a, seg.b - before->a, 0.5 * (before->colour + seg.colour))
                         : make_ring(seg.a, seg.b - seg.a, seg.colour);
      ring_vertices = w.ring(r, 0, 1, 0);
      if (!before) w.cap(r, ring_vertices, true);
    }
    const Ring end = after ? make_ring(seg.b, after->b - seg.a, 0.5 * (seg.colour + after->colour))
                           : make_ring(seg.b, seg.b - seg.a, seg.colour);
    const int next = w.ring(end, 0, 1, 0);
    w.join(ring_vertices, next);
    ring_vertices = next;
    if (!after) {
      w.cap(end, ring_vertices, false);
      ring_vertices = -1;
    }
  }
  chunk.empty = w.index.empty();
  const auto mean = colour(own_end > own_begin ? colour_sum / double(own_end - own_begin) : 0.5);
  for (int k = 0; k < 3; ++k) chunk.rgba[k] = mean[k];
  glNewList(chunk.list, GL_COMPILE);
  glBegin(GL_TRIANGLES);
  for (int v : w.index) {
    const auto c = colour(w.colour[static_cast<std::size_t>(v)]);
    glColor4f(c[0], c[1], c[2], 1.0f);
    glNormal3fv(w.normal[static_cast<std::size_t>(v)].data());
    glVertex3fv(w.position[static_cast<std::size_t>(v)].data());
  }
  glEnd();
  glEndList();
}

bool BeadMeshes::draw(const mjrContext& context, mjvScene& scene, const Eigen::Vector3d& offset) {
  if (context_ != &context) {
    // another context: its own lists
    for (Chunk& chunk : chunks_) {
      chunk.list = 0;
      chunk.dirty = true;
    }
    context_ = &context;
  }
  for (Chunk& chunk : chunks_) {
    if (chunk.list == 0) chunk.list = glGenLists(1);
    if (chunk.list == 0 || chunk.list < static_cast<unsigned>(context.baseMesh)) return false;
  }
  const float white[4] = {1, 1, 1, 1};
  const mjtNum pos[3] = {offset.x(), offset.y(), offset.z()}, size[3] = {1, 1, 1};
  for (Chunk& chunk : chunks_) {
    if (chunk.dirty) compile(chunk);
    chunk.dirty = false;
    if (chunk.empty) continue;
    if (scene.ngeom >= scene.maxgeom) return true;
    mjvGeom* g = &scene.geoms[scene.ngeom++];
    mjv_initGeom(g, mjGEOM_MESH, size, pos, nullptr, white);
    // the renderer calls a mesh geom's display list at baseMesh + dataid;
    // the geom's colour is its emission's
    g->dataid = static_cast<int>(chunk.list - static_cast<unsigned>(context.baseMesh));
    for (int k = 0; k < 4; ++k) g->rgba[k] = chunk.rgba[k];
    g->emission = 0.25f;
    g->category = mjCAT_DECOR;
  }
  return true;
}

}  // namespace ppfc::app
