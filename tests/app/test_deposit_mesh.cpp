// The bead's top as a mesh against the field's own queries: over a printed
// layer a ray down the combined mesh (skin plus bead) meets what
// skin_and_bead_ray meets, exactly on the flat top and within a cell's
// twist at the layer's edge; bare skin stays the skin's mesh.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "deposit/bead_mesh.hpp"
#include "deposit/skin_and_bead.hpp"
#include "deposit_test_support.hpp"

namespace ppfc::app {
namespace {

using test::flat_skin;
using test::print_line;
using test::test_frame;

constexpr double kMm = 1e-3;

TEST(BeadMesh, ARayDownTheMeshMeetsWhatTheFieldMeets) {
  const Eigen::Isometry3d frame = test_frame();
  const TriangleMesh skin_mesh = flat_skin(frame, 20 * kMm);
  const SurfaceQuery skin(skin_mesh);
  const GridGeometry grid =
      grid_over(frame, Eigen::Vector2d(-10, -10) * kMm, Eigen::Vector2d(10, 10) * kMm, 0.1 * kMm);
  DepositedSurface s(grid, skin_heights_below(skin, grid));
  EXPECT_EQ(bead_mesh(s, Top::current).vertex_count(), 0);
  const double h = 0.8 * kMm;
  for (int l = 0; l < 4; ++l) {
    const double y = (l - 1.5) * 0.8 * kMm;
    print_line(s, {-3 * kMm, y}, {3 * kMm, y}, 0.0, h);
  }
  const TriangleMesh bead = bead_mesh(s, Top::current);
  ASSERT_GT(bead.face_count(), 0);
  EXPECT_EQ(bead_mesh(s, Top::layer_below).vertex_count(), 0);  // the layer is still open
  const SurfaceQuery both(with_bead(skin_mesh, s, Top::current));
  const Eigen::Vector3d up = frame.linear().col(2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-4 * kMm, 4 * kMm), y(-2.5 * kMm, 2.5 * kMm);
  int on_top = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d xy(x(rng), y(rng));
    const Eigen::Vector3d origin = grid.to_rest(Eigen::Vector3d(xy.x(), xy.y(), 5 * kMm));
    const auto mesh_hit = both.ray(origin, -up, 0.1);
    const auto field_hit = skin_and_bead_ray(skin, s, Top::current, origin, -up, 0.1);
    ASSERT_TRUE(mesh_hit && field_hit) << "seed 3, ray " << k;
    SCOPED_TRACE(::testing::Message() << "at " << xy.transpose() * 1e3 << " mm");
    // a cell from the edge cells (half full), whose slope tips the normals beside them
    const bool flat = std::abs(xy.x()) < 2.7 * kMm && std::abs(xy.y()) < 1.4 * kMm;
    if (flat) {
      ++on_top;
      EXPECT_NEAR(mesh_hit->distance, 5 * kMm - h, 1e-12) << "seed 3, ray " << k;
    }
    EXPECT_NEAR(mesh_hit->distance, field_hit->distance, 0.25 * h) << "seed 3, ray " << k;
    EXPECT_NEAR(mesh_hit->normal.dot(up), 1.0, flat ? 1e-12 : 2.0) << "seed 3, ray " << k;
  }
  EXPECT_GT(on_top, 100);
  // the volume under the mesh's cells equals the field's: the same nodes, the same heights
  double under = 0.0;
  for (int f = 0; f < bead.face_count(); ++f) {
    double mean = 0.0;
    for (int c = 0; c < 3; ++c) mean += grid.to_local(bead.vertices.col(bead.faces(c, f))).z();
    under += mean / 3.0 * 0.5 * grid.node_area();
  }
  EXPECT_NEAR(under, s.integrated_volume(), 1e-9 * s.integrated_volume());
}

}  // namespace
}  // namespace ppfc::app
