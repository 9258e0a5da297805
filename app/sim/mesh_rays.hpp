#pragma once

// MuJoCo 2.2's mj_rayMesh tests a ray against every face of a mesh whose
// box it enters: on the skin's tiles about 130 faces a ray, most of a lab
// run's rangefinder cost. MeshRays gives the same answer from the few faces
// near the ray: a bounding volume hierarchy over each mesh's faces, in the
// mesh's own frame, and for the faces whose (slightly grown) boxes the ray
// meets, mj_rayMesh's own arithmetic (engine_ray.c of 2.2.2: the geom's box
// test, the ray mapped into the mesh's frame, the basis of the plane normal
// to it, each face's planar test and plane intersection), so the distance is
// the one mj_rayMesh returns, to the bit. A face whose box the ray misses by
// more than the margin fails mj_rayMesh's planar test, or its hit lies
// behind the ray's origin or beyond the limit asked for.

#include <mujoco/mujoco.h>

#include <vector>

#include "sim/box_tree.hpp"

namespace ppfc::app {

class MeshRays {
 public:
  MeshRays() = default;  // no meshes
  // the hierarchy of every mesh of model
  explicit MeshRays(const mjModel& model);

  // mj_rayMesh(m, d, geom, pnt, vec) of mesh geom `geom` of the model this
  // was built from, except that a mesh whose nearest hit lies farther than
  // limit along vec (unit) may give -1 (no hit) instead
  double cast(const mjModel* m, const mjData* d, int geom, const mjtNum* pnt, const mjtNum* vec,
              double limit) const;

 private:
  struct Face {
    mjtNum v[3][3];  // the vertices as mj_rayMesh converts them from float
  };
  struct Mesh {
    int first = 0;  // its faces in faces_
    BoxTree faces;  // over their boxes, grown by a margin
  };
  std::vector<Mesh> meshes_;
  std::vector<Face> faces_;
};

}  // namespace ppfc::app
