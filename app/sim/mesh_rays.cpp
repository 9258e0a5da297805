#include "sim/mesh_rays.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

constexpr int kLeafFaces = 4;
// m: a node's box grows by this, far above the rounding of a face's planar
// test (about 1e-16 m on a skin 0.5 m from the origin)
constexpr double kMargin = 1e-7;

// engine_ray.c's ray_map: the ray in the geom's frame
void ray_map(const mjtNum* pos, const mjtNum* mat, const mjtNum* pnt, const mjtNum* vec,
             mjtNum* lpnt, mjtNum* lvec) {
  const mjtNum dif[3] = {pnt[0] - pos[0], pnt[1] - pos[1], pnt[2] - pos[2]};
  lpnt[0] = mat[0] * dif[0] + mat[3] * dif[1] + mat[6] * dif[2];
  lpnt[1] = mat[1] * dif[0] + mat[4] * dif[1] + mat[7] * dif[2];
  lpnt[2] = mat[2] * dif[0] + mat[5] * dif[1] + mat[8] * dif[2];
  lvec[0] = mat[0] * vec[0] + mat[3] * vec[1] + mat[6] * vec[2];
  lvec[1] = mat[1] * vec[0] + mat[4] * vec[1] + mat[7] * vec[2];
  lvec[2] = mat[2] * vec[0] + mat[5] * vec[1] + mat[8] * vec[2];
}

// engine_ray.c's ray_triangle: the distance along lvec to the face, -1 when missed
mjtNum ray_triangle(const mjtNum v[][3], const mjtNum* lpnt, const mjtNum* lvec, const mjtNum* b0,
                    const mjtNum* b1) {
  mjtNum dif[3][3];
  for (int i = 0; i < 3; i++) {
    for (int j = 0; j < 3; j++) dif[i][j] = v[i][j] - lpnt[j];
  }
  // the vertices in the plane normal to the ray
  mjtNum planar[3][2];
  for (int i = 0; i < 3; i++) {
    planar[i][0] = mju_dot3(b0, dif[i]);
    planar[i][1] = mju_dot3(b1, dif[i]);
  }
  if ((planar[0][0] > 0 && planar[1][0] > 0 && planar[2][0] > 0) ||
      (planar[0][0] < 0 && planar[1][0] < 0 && planar[2][0] < 0) ||
      (planar[0][1] > 0 && planar[1][1] > 0 && planar[2][1] > 0) ||
      (planar[0][1] < 0 && planar[1][1] < 0 && planar[2][1] < 0)) {
    return -1;
  }
  // the origin inside the face's projection: A t = b, A = (p0 - p2, p1 - p2), b = -p2
  const mjtNum A[4] = {planar[0][0] - planar[2][0], planar[1][0] - planar[2][0],
                       planar[0][1] - planar[2][1], planar[1][1] - planar[2][1]};
  const mjtNum b[2] = {-planar[2][0], -planar[2][1]};
  const mjtNum det = A[0] * A[3] - A[1] * A[2];
  if (std::fabs(det) < mjMINVAL) return -1;
  const mjtNum t0 = (A[3] * b[0] - A[1] * b[1]) / det;
  const mjtNum t1 = (-A[2] * b[0] + A[0] * b[1]) / det;
  if (t0 < 0 || t1 < 0 || t0 + t1 > 1) return -1;
  // the ray against the face's plane
  mju_sub3(dif[0], v[0], v[2]);
  mju_sub3(dif[1], v[1], v[2]);
  mju_sub3(dif[2], lpnt, v[2]);
  mjtNum nrm[3];
  mju_cross(nrm, dif[0], dif[1]);
  const mjtNum denom = mju_dot3(lvec, nrm);
  if (std::fabs(denom) < mjMINVAL) return -1;
  return -mju_dot3(dif[2], nrm) / denom;
}

// whether p + t v, 0 <= t <= length, meets box (slabs; inv = 1 / v)
bool segment_meets(const Eigen::AlignedBox3d& box, const mjtNum* p, const mjtNum* v,
                   const double* inv, double length) {
  double near = 0.0, far = length;
  for (int a = 0; a < 3; ++a) {
    if (v[a] == 0.0) {
      if (p[a] < box.min()(a) || p[a] > box.max()(a)) return false;
      continue;
    }
    double t0 = (box.min()(a) - p[a]) * inv[a], t1 = (box.max()(a) - p[a]) * inv[a];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return false;
  }
  return true;
}

}  // namespace

MeshRays::MeshRays(const mjModel& m) : meshes_(static_cast<std::size_t>(m.nmesh)) {
  for (int mesh = 0; mesh < m.nmesh; ++mesh) {
    const int count = m.mesh_facenum[mesh];
    if (count <= 0) continue;
    unsorted_.resize(static_cast<std::size_t>(count));
    std::vector<Eigen::Vector3d> centres(static_cast<std::size_t>(count));
    for (int f = 0; f < count; ++f) {
      const int* face = m.mesh_face + 3 * (m.mesh_faceadr[mesh] + f);
      Face& out = unsorted_[static_cast<std::size_t>(f)];
      for (int i = 0; i < 3; ++i) {
        const float* vf = m.mesh_vert + 3 * (face[i] + m.mesh_vertadr[mesh]);
        for (int j = 0; j < 3; ++j) out.v[i][j] = static_cast<mjtNum>(vf[j]);
      }
      centres[static_cast<std::size_t>(f)] =
          (Eigen::Vector3d(out.v[0]) + Eigen::Vector3d(out.v[1]) + Eigen::Vector3d(out.v[2])) / 3.0;
    }
    std::vector<int> order(static_cast<std::size_t>(count));
    for (int f = 0; f < count; ++f) order[static_cast<std::size_t>(f)] = f;
    meshes_[static_cast<std::size_t>(mesh)].root = build(order, centres, 0, count);
  }
  unsorted_.clear();
  unsorted_.shrink_to_fit();
}

// the node over order[begin, end), split at the median of the centres along
// their widest axis; returns its index
int MeshRays::build(std::vector<int>& order, const std::vector<Eigen::Vector3d>& centres, int begin,
                    int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, spread;
  for (int i = begin; i < end; ++i) {
    const Face& f = unsorted_[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    for (const auto& v : f.v) box.extend(Eigen::Vector3d(v));
    spread.extend(centres[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
  }
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(kMargin);
  nodes_[static_cast<std::size_t>(index)].box =
      Eigen::AlignedBox3d(box.min() - grow, box.max() + grow);
  if (end - begin <= kLeafFaces) {
    Node& leaf = nodes_[static_cast<std::size_t>(index)];
    leaf.first = static_cast<int>(faces_.size());
    leaf.count = end - begin;
    for (int i = begin; i < end; ++i) {
      faces_.push_back(unsorted_[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
    }
    return index;
  }
  int axis = 0;
  spread.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                   [&](int a, int b) {
                     return centres[static_cast<std::size_t>(a)](axis) <
                            centres[static_cast<std::size_t>(b)](axis);
                   });
  build(order, centres, begin, middle);
  const int right = build(order, centres, middle, end);
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

// mj_rayMesh: the geom's box, the ray in the mesh's frame and the basis
// normal to it as there, then the faces the hierarchy leaves
double MeshRays::cast(const mjModel* m, const mjData* d, int geom, const mjtNum* pnt,
                      const mjtNum* vec, double limit) const {
  const mjtNum* pos = d->geom_xpos + 3 * geom;
  const mjtNum* mat = d->geom_xmat + 9 * geom;
  if (mju_rayGeom(pos, mat, m->geom_size + 3 * geom, pnt, vec, mjGEOM_BOX) < 0) return -1;
  const int root = meshes_[static_cast<std::size_t>(m->geom_dataid[geom])].root;
  if (root < 0) return -1;
  mjtNum lpnt[3], lvec[3];
  ray_map(pos, mat, pnt, vec, lpnt, lvec);
  mjtNum b0[3] = {1, 1, 1}, b1[3];
  if (std::fabs(lvec[0]) >= std::fabs(lvec[1]) && std::fabs(lvec[0]) >= std::fabs(lvec[2])) {
    b0[0] = 0;
  } else if (std::fabs(lvec[1]) >= std::fabs(lvec[2])) {
    b0[1] = 0;
  } else {
    b0[2] = 0;
  }
  mju_addScl3(b1, b0, lvec, -mju_dot3(lvec, b0) / mju_dot3(lvec, lvec));
  mju_normalize3(b1);
  mju_cross(b0, b1, lvec);
  mju_normalize3(b0);

  double inv[3];
  for (int a = 0; a < 3; ++a) inv[a] = lvec[a] != 0.0 ? 1.0 / lvec[a] : 0.0;
  const double length = limit + kMargin;
  mjtNum x = -1;
  int stack[64];
  int top = 0;
  stack[top++] = root;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!segment_meets(node.box, lpnt, lvec, inv, length)) continue;
    if (node.count == 0) {
      stack[top++] = node.right;
      stack[top++] = static_cast<int>(&node - nodes_.data()) + 1;
      continue;
    }
    for (int f = node.first; f < node.first + node.count; ++f) {
      const mjtNum sol = ray_triangle(faces_[static_cast<std::size_t>(f)].v, lpnt, lvec, b0, b1);
      if (sol >= 0 && (x < 0 || sol < x)) x = sol;
    }
  }
  return x;
}

}  // namespace ppfc::app
