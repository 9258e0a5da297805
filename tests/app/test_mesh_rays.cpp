// MeshRays against MuJoCo's own mj_rayMesh: the same distance, to the bit,
// for rays from anywhere in any direction over tiled skins (wavy, concave),
// rays grazing the faces and rays along the axes.

#include "plant_test_support.hpp"
#include "sim/mesh_rays.hpp"

namespace ppfc::app {
namespace {

// mj_rayMesh and MeshRays for every mesh geom of model, rays from points in
// the box [lo, hi] towards points near the skin's centre, or along an axis
int compare_rays(const TestMesh& skin, int rays, unsigned seed, double limit) {
  ModelPtr model = load_scene(scene_file(), binary_stl(skin),
                              Isometry3d(Eigen::Translation3d(0.5, 0, 0.1)), Vector3d::Zero());
  DataPtr data = make_data(model.get());
  mj_forward(model.get(), data.get());
  const MeshRays mesh_rays(*model);
  std::mt19937 rng(seed);
  int hits = 0;
  for (int k = 0; k < rays; ++k) {
    const Vector3d from(test::uniform(rng, 0.4, 0.6), test::uniform(rng, -0.1, 0.1),
                        test::uniform(rng, 0.05, 0.3));
    Vector3d dir;
    if (k % 5 == 0) {
      dir = Vector3d::Zero();
      dir(k % 3) = k % 2 ? 1.0 : -1.0;  // along an axis: zero components
    } else {
      const Vector3d to(test::uniform(rng, 0.45, 0.55), test::uniform(rng, -0.05, 0.05),
                        test::uniform(rng, 0.08, 0.16));
      dir = (to - from).normalized();
      if (k % 7 == 0) dir.z() *= 1e-4;  // grazing
      dir.normalize();
    }
    for (int g = 0; g < model->ngeom; ++g) {
      if (model->geom_type[g] != mjGEOM_MESH) continue;
      const double expected = mj_rayMesh(model.get(), data.get(), g, from.data(), dir.data());
      const double got = mesh_rays.cast(model.get(), data.get(), g, from.data(), dir.data(), limit);
      if (expected > limit) {
        // beyond the limit: either answer, never a nearer hit
        EXPECT_TRUE(got == -1 || got == expected) << "ray " << k << " geom " << g;
        continue;
      }
      EXPECT_EQ(got, expected) << "ray " << k << " geom " << g << " from " << from.transpose()
                               << " along " << dir.transpose();
      hits += expected >= 0;
    }
  }
  return hits;
}

TEST(MeshRays, AWavySkinInTilesGivesMjRayMeshsDistances) {
  const int hits = compare_rays(wavy_cap(60), 400, 3, mjMAXVAL);
  EXPECT_GT(hits, 150);
}

TEST(MeshRays, AConcaveSkinGivesMjRayMeshsDistances) {
  // a bowl: rays meet its walls twice, the nearer hit counts
  const int hits = compare_rays(open_bowl(0.02f, 0.06f, 0.04f, 48), 400, 5, mjMAXVAL);
  EXPECT_GT(hits, 200);
}

TEST(MeshRays, ALimitOnlyDropsFartherHits) {
  const int hits = compare_rays(wavy_cap(60), 400, 7, 0.12);
  EXPECT_GT(hits, 50);
}

}  // namespace
}  // namespace ppfc::app
