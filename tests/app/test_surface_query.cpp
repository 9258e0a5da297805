// Ray and closest-point queries of a surface against brute force, and rays
// through the edge two triangles share.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"
#include "surface/path_planner.hpp"
#include "surface/patterns.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"
#include "surface/triangle.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::uniform;

SkinParams coarse_skin(double resolution_mm = 2.0) {
  SkinParams skin;
  skin.resolution_mm = resolution_mm;
  return skin;
}

// ---------------------------------------------------------------- queries

// the skin moved somewhere arbitrary, so that no axis is special
TriangleMesh query_mesh() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_zyx_deg({10.0, -20.0, 35.0});
  t.translation() << 0.4, -0.1, 0.2;
  return generate_skin(coarse_skin(2.0), 9).transformed(t);
}

std::optional<SurfaceHit> brute_force_ray(const TriangleMesh& m, const Eigen::Vector3d& o,
                                          const Eigen::Vector3d& d, double t_max) {
  std::optional<SurfaceHit> best;
  for (int f = 0; f < m.face_count(); ++f) {
    double t, u, v;
    const Eigen::Vector3d a = m.vertices.col(m.faces(0, f)), b = m.vertices.col(m.faces(1, f)),
                          c = m.vertices.col(m.faces(2, f));
    if (ray_triangle(o, d, a, b, c, t_max, t, u, v) && (!best || t < best->distance)) {
      best = SurfaceHit{a + u * (b - a) + v * (c - a), Eigen::Vector3d::Zero(), t, f};
    }
  }
  return best;
}

TEST(SurfaceQuery, RaysMatchBruteForce) {
  const TriangleMesh m = query_mesh();
  const SurfaceQuery query(m);
  const unsigned seed = 21;
  std::mt19937 rng(seed);
  const Eigen::AlignedBox3d box = query.bounds();
  int hits = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::Vector3d o;
    for (int i = 0; i < 3; ++i) o(i) = uniform(rng, box.min()(i) - 0.05, box.max()(i) + 0.05);
    // half the rays aim at a vertex, so that many hit
    Eigen::Vector3d d = trial % 2 == 0
                            ? ppfc::test::random_unit(rng)
                            : Eigen::Vector3d(m.vertices.col(rng() % m.vertex_count()) - o);
    d.normalize();
    const double t_max = uniform(rng, 0.05, 0.5);
    const std::optional<SurfaceHit> fast = query.ray(o, d, t_max),
                                    slow = brute_force_ray(m, o, d, t_max);
    ASSERT_EQ(fast.has_value(), slow.has_value()) << "trial " << trial << " seed " << seed;
    if (!fast) continue;
    ++hits;
    ASSERT_NEAR(fast->distance, slow->distance, 1e-12) << "trial " << trial << " seed " << seed;
    ASSERT_LT((fast->point - slow->point).norm(), 1e-12) << "trial " << trial;
    ASSERT_NEAR(fast->normal.norm(), 1.0, 1e-12);
    ASSERT_LT((fast->point - (o + fast->distance * d)).norm(), 1e-12);
  }
  EXPECT_GT(hits, 400);
}

TEST(SurfaceQuery, ClosestPointsMatchBruteForce) {
  const TriangleMesh m = query_mesh();
  const SurfaceQuery query(m);
  const unsigned seed = 22;
  std::mt19937 rng(seed);
  const Eigen::AlignedBox3d box = query.bounds();
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::Vector3d p;
    // near the surface and far from it
    if (trial % 2 == 0) {
      p = m.vertices.col(rng() % m.vertex_count()) + 0.003 * ppfc::test::random_unit(rng);
    } else {
      for (int i = 0; i < 3; ++i) p(i) = uniform(rng, box.min()(i) - 0.2, box.max()(i) + 0.2);
    }
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
    for (int f = 0; f < m.face_count(); ++f) {
      const TrianglePoint c =
          closest_point_on_triangle(p, m.vertices.col(m.faces(0, f)), m.vertices.col(m.faces(1, f)),
                                    m.vertices.col(m.faces(2, f)));
      if ((c.point - p).norm() < best) {
        best = (c.point - p).norm();
        best_point = c.point;
      }
    }
    const SurfaceHit hit = query.closest(p);
    ASSERT_NEAR(hit.distance, best, 1e-12) << "trial " << trial << " seed " << seed;
    ASSERT_LT((hit.point - best_point).norm(), 1e-12) << "trial " << trial << " seed " << seed;
    ASSERT_NEAR(hit.normal.norm(), 1.0, 1e-12);
  }
}

TEST(Triangle, ClosestPointBeatsEverySampledPoint) {
  const unsigned seed = 23;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a = ppfc::test::random_unit(rng), b = ppfc::test::random_unit(rng),
                          c = ppfc::test::random_unit(rng);
    const Eigen::Vector3d p = 2.0 * ppfc::test::random_unit(rng) * uniform(rng, 0.0, 1.0);
    const TrianglePoint q = closest_point_on_triangle(p, a, b, c);
    ASSERT_GE(q.u, -1e-15);
    ASSERT_GE(q.v, -1e-15);
    ASSERT_LE(q.u + q.v, 1.0 + 1e-15);
    ASSERT_LT((q.point - (a + q.u * (b - a) + q.v * (c - a))).norm(), 1e-12);
    const double d = (q.point - p).norm();
    const int n = 60;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d s = a + (b - a) * i / n + (c - a) * j / n;
        ASSERT_LE(d, (s - p).norm() + 1e-12) << "trial " << trial << " seed " << seed;
      }
    }
  }
}

// A ray exactly through the edge two triangles share hits the surface: the
// exact barycentric tests missed both for some rays, so the path planner's
// projection fell through the forearm to its far side (seen in a sweep).
TEST(SurfaceQuery, RaysThroughASharedEdgeHitTheSurface) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto random_vector = [&](double scale) -> Eigen::Vector3d {
    return Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * scale;
  };
  for (int trial = 0; trial < 20000; ++trial) {
    // two skin-sized triangles around a shared edge a-c, half a metre from the origin
    const Eigen::Vector3d offset(0.45, 0.0, 0.18);
    const Eigen::Vector3d a = offset + random_vector(1e-3), c = offset + random_vector(1e-3);
    const Eigen::Vector3d side = (c - a).cross(Eigen::Vector3d::UnitZ()).normalized() * 5e-4;
    const Eigen::Vector3d b = 0.5 * (a + c) + side + random_vector(1e-4),
                          d = 0.5 * (a + c) - side + random_vector(1e-4);
    const double s = std::uniform_real_distribution<double>(0.01, 0.99)(rng);
    const Eigen::Vector3d on_edge = a + s * (c - a);
    const Eigen::Vector3d dir = (Eigen::Vector3d(0, 0, -1) + random_vector(0.3)).normalized();
    const Eigen::Vector3d origin = on_edge - 0.01 * dir;
    double t = 0, u = 0, v = 0, t2 = 0, u2 = 0, v2 = 0;
    const bool first = ray_triangle(origin, dir, a, b, c, 1.0, t, u, v);
    const bool second = ray_triangle(origin, dir, a, c, d, 1.0, t2, u2, v2);
    ASSERT_TRUE(first || second) << "trial " << trial << " fell through the edge: u " << u << " v "
                                 << v << " t " << t << ", u " << u2 << " v " << v2 << " t " << t2;
    EXPECT_NEAR(first ? t : t2, 0.01, 1e-12);
  }
}

}  // namespace
}  // namespace ppfc::app
