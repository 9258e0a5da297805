#pragma once

// Ray and closest-point queries on a triangle mesh, through an axis-aligned
// bounding-box hierarchy built once. Every query is exact (the same triangle
// tests as a brute-force loop), allocation-free and takes microseconds on a
// 100k-triangle mesh.
//
// Why an own BVH rather than nanoflann over centroids: a k-d tree of
// centroids answers "nearest centroid", and turning that into an exact
// closest point needs a search radius of the largest triangle's size, and a
// ray query cannot be posed to it at all. A BVH over the triangles' boxes
// answers both exactly with one traversal each.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "surface/mesh.hpp"

namespace ppfc::app {

struct SurfaceHit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, outward, from the vertex normals
  double distance = 0.0;                              // along the ray, or from the query point
  int face = -1;
};

// whether p lies behind the surface, c being p's closest point on it
// (SurfaceQuery::closest): on the far side of c's outward normal
inline bool behind(const SurfaceHit& c, const Eigen::Vector3d& p) {
  return c.normal.dot(p - c.point) < 0;
}

class SurfaceQuery {
 public:
  // validates the mesh (ppfc::Error) and builds the hierarchy
  explicit SurfaceQuery(TriangleMesh mesh);

  // first hit of origin + t dir, 0 <= t <= max_distance (dir unit)
  std::optional<SurfaceHit> ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                double max_distance) const;
  // the closest point on the triangles
  SurfaceHit closest(const Eigen::Vector3d& p) const;

  const TriangleMesh& mesh() const { return mesh_; }
  Eigen::AlignedBox3d bounds() const;
  int depth() const { return depth_; }

  // the outward normal at barycentric (u, v) of a face: the vertex normals
  // interpolated and normalised
  Eigen::Vector3d interpolated_normal(int face, double u, double v) const;

 private:
  static constexpr int kLeafSize = 4;
  static constexpr int kMaxDepth = 60;

  // a leaf holds slots [first, first + count); an inner node's children are
  // the next node and node `first`
  struct Node {
    double lo[3];
    double hi[3];
    int first = 0;
    int count = 0;
  };

  int build(std::vector<int>& order, const Eigen::Matrix3Xd& centroids, int begin, int end,
            int depth);
  SurfaceHit hit_at(int slot, double u, double v, const Eigen::Vector3d& point,
                    double distance) const;

  TriangleMesh mesh_;
  std::vector<Node> nodes_;
  // triangle corners in leaf order, for locality
  Eigen::Matrix3Xd a_, b_, c_;
  std::vector<int> face_;  // mesh face of each slot
  int depth_ = 0;
};

}  // namespace ppfc::app
