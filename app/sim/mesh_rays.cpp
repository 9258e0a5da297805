#include "sim/mesh_rays.hpp"

#include <algorithm>
#include <cmath>

namespace ppfc::app {

namespace {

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

}  // namespace

MeshRays::MeshRays(const mjModel& m) : meshes_(static_cast<std::size_t>(m.nmesh)) {
  faces_.reserve(static_cast<std::size_t>(m.nmeshface));
  for (int mesh = 0; mesh < m.nmesh; ++mesh) {
    Mesh& out = meshes_[static_cast<std::size_t>(mesh)];
    out.first = static_cast<int>(faces_.size());
    std::vector<Eigen::AlignedBox3d> boxes;
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(kMargin);
    for (int f = 0; f < m.mesh_facenum[mesh]; ++f) {
      const int* face = m.mesh_face + 3 * (m.mesh_faceadr[mesh] + f);
      Face& v = faces_.emplace_back();
      Eigen::AlignedBox3d box;
      for (int i = 0; i < 3; ++i) {
        const float* vf = m.mesh_vert + 3 * (face[i] + m.mesh_vertadr[mesh]);
        for (int j = 0; j < 3; ++j) v.v[i][j] = static_cast<mjtNum>(vf[j]);
        box.extend(Eigen::Vector3d(v.v[i]));
      }
      boxes.emplace_back(box.min() - grow, box.max() + grow);
    }
    out.faces = BoxTree(boxes);
  }
}

// mj_rayMesh: the geom's box, the ray in the mesh's frame and the basis
// normal to it as there, then the faces near the ray
double MeshRays::cast(const mjModel* m, const mjData* d, int geom, const mjtNum* pnt,
                      const mjtNum* vec, double limit) const {
  const mjtNum* pos = d->geom_xpos + 3 * geom;
  const mjtNum* mat = d->geom_xmat + 9 * geom;
  if (mju_rayGeom(pos, mat, m->geom_size + 3 * geom, pnt, vec, mjGEOM_BOX) < 0) return -1;
  const Mesh& mesh = meshes_[static_cast<std::size_t>(m->geom_dataid[geom])];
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
  mjtNum x = -1;
  mesh.faces.segment(lpnt, lvec, inv, limit + kMargin, 0.0, [&](int f) {
    const mjtNum sol =
        ray_triangle(faces_[static_cast<std::size_t>(mesh.first + f)].v, lpnt, lvec, b0, b1);
    if (sol >= 0 && (x < 0 || sol < x)) x = sol;
  });
  return x;
}

}  // namespace ppfc::app
