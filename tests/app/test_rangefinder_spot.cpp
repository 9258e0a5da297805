// The rangefinder's spot (Plant::spot_range) on curved skins, against the
// mean range over the spot's disk computed here from the surface's own
// equation (polar midpoint quadrature of the exact ray-surface distance), not
// from any mesh: a cylinder seen across its axis (curved one way, convex) and
// a spherical bowl (curved both ways, concave). On a plane, the only case
// tested before, any spot reads its centre ray; here the disk's mean lies
// 50-100 um from it.

#include <functional>

#include "plant_test_support.hpp"

namespace ppfc::app {
namespace {

// the range along +z from the sensor's plane at lateral (x, y), m
using Depth = std::function<double(double x, double y)>;

// a closed solid in the sensor's frame (z along the beam): its face towards
// the sensor z = depth(x, y) on an nx x ny grid over [-a, a] x [-b, b], a
// flat back 10 mm beyond and four walls; every face turned to face out of
// the solid (away from its centre)
TestMesh solid_under(const Depth& depth, double a, double b, int nx, int ny) {
  TestMesh m;
  const double back = depth(0, 0) + 0.01;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const double x = -a + 2 * a * i / nx, y = -b + 2 * b * j / ny;
      m.vertices.push_back({float(x), float(y), float(depth(x, y))});
    }
  }
  const int first_back = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      m.vertices.push_back({float(-a + 2 * a * i / nx), float(-b + 2 * b * j / ny), float(back)});
    }
  }
  const auto at = [ny](int i, int j) { return i * (ny + 1) + j; };
  for (int layer : {0, first_back}) {
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < ny; ++j) {
        m.faces.push_back({layer + at(i, j), layer + at(i + 1, j), layer + at(i + 1, j + 1)});
        m.faces.push_back({layer + at(i, j), layer + at(i + 1, j + 1), layer + at(i, j + 1)});
      }
    }
  }
  // the walls: each boundary edge of the front joined to the same edge of the back
  const auto wall = [&](int p, int q) {
    m.faces.push_back({p, q, first_back + q});
    m.faces.push_back({p, first_back + q, first_back + p});
  };
  for (int i = 0; i < nx; ++i) wall(at(i, 0), at(i + 1, 0)), wall(at(i, ny), at(i + 1, ny));
  for (int j = 0; j < ny; ++j) wall(at(0, j), at(0, j + 1)), wall(at(nx, j), at(nx, j + 1));
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const Eigen::Vector3f& v : m.vertices) centre += v;
  centre /= static_cast<float>(m.vertices.size());
  for (std::array<int, 3>& f : m.faces) {
    const Eigen::Vector3f &p = m.vertices[f[0]], &q = m.vertices[f[1]], &r = m.vertices[f[2]];
    if ((q - p).cross(r - p).dot((p + q + r) / 3 - centre) < 0) std::swap(f[1], f[2]);
  }
  return m;
}

// the mean of depth over the disk of radius rho: midpoint rule in r and theta
double disk_mean(const Depth& depth, double rho) {
  const int rings = 400, spokes = 800;
  double sum = 0, weight = 0;
  for (int i = 0; i < rings; ++i) {
    const double r = (i + 0.5) * rho / rings;
    for (int k = 0; k < spokes; ++k) {
      const double theta = (k + 0.5) * 2 * M_PI / spokes;
      sum += r * depth(r * std::cos(theta), r * std::sin(theta));
      weight += r;
    }
  }
  return sum / weight;
}

// the skin solid placed in the ready pose's tool frame, the sensor at the tip
Plant plant_looking_at(const TestMesh& solid) {
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  forward_kinematics(model, test::panda_ready_pose(), kin);
  SceneLayout layout;
  layout.skin_pose.linear() = kin.R;
  layout.skin_pose.translation() = kin.p;
  Plant plant(load_scene(scene_file(), binary_stl(solid), layout));
  plant.reset(test::panda_ready_pose());
  return plant;
}

constexpr double kDepth = 5e-3;    // m from the sensor to the surface's nearest point
constexpr double kRadius = 10e-3;  // m, the curvature radius of both surfaces
constexpr double kSpot = 4e-3;     // m, the spot's diameter

TEST_F(PlantTest, ASpotOnACylinderIsTheMeanOverItsDisk) {
  // the cylinder's top line under the sensor along x: depth d + R - sqrt(R^2 - y^2)
  const Depth cylinder = [](double, double y) {
    return kDepth + kRadius - std::sqrt(kRadius * kRadius - y * y);
  };
  // 600 facets across 11 mm: each chord's sagitta (s^2 / 8R) is 4 nm
  Plant plant = plant_looking_at(solid_under(cylinder, 5e-3, 5.5e-3, 2, 600));
  const double rho = kSpot / 2, expected = disk_mean(cylinder, rho);
  const double spot = plant.spot_range(kSpot), centre = plant.range();
  RecordProperty("disk_mean_um", std::to_string(expected * 1e6));
  RecordProperty("spot_minus_disk_mean_um", std::to_string((spot - expected) * 1e6));
  EXPECT_NEAR(centre, kDepth, 1e-8);
  // the spot is no centre ray: the disk's mean lies rho^2 / 8R (50 um) beyond it
  EXPECT_NEAR(spot - centre, rho * rho / (8 * kRadius), 0.05 * rho * rho / (8 * kRadius));
  // three rays average y^2 exactly, y^4 not: 3/32 rho^4 against the disk's
  // 4/32, 1 / (8 R^3) of it in depth (0.06 um); plus the facets' 4 nm and
  // MuJoCo's single-precision vertices (1 nm at 5 mm)
  const double ring = std::pow(rho, 4) / 32 / (8 * std::pow(kRadius, 3));
  EXPECT_NEAR(spot, expected, ring + 0.05e-6);
  // and the three rays' own mean, that much short of the disk's: the facets only
  EXPECT_NEAR(spot, expected - ring, 0.05e-6);
}

TEST_F(PlantTest, ASpotInABowlIsTheMeanOverItsDisk) {
  // a sphere's inside seen from its centre's side: depth d - (R - sqrt(R^2 - r^2))
  const Depth bowl = [](double x, double y) {
    return kDepth - (kRadius - std::sqrt(kRadius * kRadius - x * x - y * y));
  };
  // a 0.05 mm grid: a linear facet misses a sphere by at most (0.05 sqrt 2)^2 / 8R,
  // 0.06 um
  Plant plant = plant_looking_at(solid_under(bowl, 3e-3, 3e-3, 120, 120));
  const double rho = kSpot / 2, expected = disk_mean(bowl, rho);
  const double spot = plant.spot_range(kSpot), centre = plant.range();
  RecordProperty("disk_mean_um", std::to_string(expected * 1e6));
  RecordProperty("spot_minus_disk_mean_um", std::to_string((spot - expected) * 1e6));
  EXPECT_NEAR(centre, kDepth, 1e-8);
  // the spot is no centre ray: the disk's mean lies rho^2 / 4R (100 um) nearer
  EXPECT_NEAR(centre - spot, rho * rho / (4 * kRadius), 0.05 * rho * rho / (4 * kRadius));
  // three rays give r^4 = rho^4 / 4 where the disk averages rho^4 / 3: 1 / (8 R^3)
  // of the difference in depth (0.17 um); and the facets' 0.06 um
  const double ring = std::pow(rho, 4) / 12 / (8 * std::pow(kRadius, 3));
  const double facets = std::pow(0.05e-3, 2) / (4 * kRadius);
  EXPECT_NEAR(spot, expected, ring + facets);
  // and the three rays' own mean, that much beyond the disk's: the facets only
  EXPECT_NEAR(spot, expected + ring, facets);
}

// The spot's rays on a moving, tiled skin, with a mount beside the nozzle
// aimed at the tip's point (the lab's) and a range limit: each ray's range is
// mj_ray's from its origin, every geom tested (the plant tests the skin's
// tiles nearest first and stops at the nearest hit), and the spot their mean,
// to the bit once a reset placed the skin (to rounding while it moves)
TEST_F(PlantTest, ASpotOnAMovingTiledSkinIsMjRayOfEachRay) {
  SceneLayout layout;
  layout.skin_pose = box_pose_below_ready_tool();
  layout.skin_pose.translation() += 0.065 * layout.skin_pose.linear().col(2);
  layout.movable_skin = true;
  layout.rangefinder_offset = Vector3d(0.0, 0.02, -0.05);
  layout.rangefinder_direction = Vector3d(0.0, -20.0, 50.8).normalized();
  Plant plant(load_scene(scene_file(), binary_stl(wavy_cap(125)), layout));
  constexpr double kLimit = 0.09;
  plant.set_range_limit(kLimit);
  ModelPtr reference_model(mj_copyModel(nullptr, plant.model()));
  DataPtr reference = make_data(reference_model.get());
  const int site = mj_name2id(plant.model(), mjOBJ_SITE, kRangefinderSite);
  const int body = plant.model()->site_bodyid[site];
  std::mt19937 rng(17);
  int hits = 0;
  for (int k = 0; k < 40; ++k) {
    VectorXd q = test::panda_ready_pose();
    for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.04, 0.04);
    const Vector3d offset(test::uniform(rng, -2e-3, 2e-3), test::uniform(rng, -2e-3, 2e-3),
                          test::uniform(rng, -2e-3, 2e-3));
    // the skin moved since the last reset (its geoms placed by the plant, to
    // rounding), then placed by the reset itself (where MuJoCo puts them)
    plant.reset(q);
    plant.set_skin_offset(offset);
    const double moved = plant.spot_range(kSpot);
    plant.reset(q);
    const double spot = plant.spot_range(kSpot);
    std::memcpy(reference->qpos, plant.data()->qpos, sizeof(mjtNum) * 7);
    Eigen::Map<Vector3d>(reference->mocap_pos) = layout.skin_pose.translation() + offset;
    mj_forward(reference_model.get(), reference.get());
    const Isometry3d sensor = plant.rangefinder_pose();
    const Vector3d axis = sensor.linear().col(2);
    const double radius = kSpot / (2.0 * std::sqrt(2.0));
    double sum = 0.0;
    int seen = 0;
    for (int i = 0; i < Plant::kSpotRays; ++i) {
      const double angle = 2.0 * M_PI * i / Plant::kSpotRays;
      const Vector3d origin =
          sensor * Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.0);
      int geom = -1;
      const double r = mj_ray(reference_model.get(), reference.get(), origin.data(), axis.data(),
                              nullptr, 1, body, &geom);
      if (r < 0 || r > kLimit) continue;
      sum += r;
      ++seen;
    }
    const double expected = seen > 0 ? sum / seen : -1.0;
    EXPECT_EQ(spot, expected) << "k " << k;
    EXPECT_NEAR(moved, expected, 1e-12) << "k " << k;
    hits += seen == Plant::kSpotRays;
  }
  EXPECT_GT(hits, 30);
}

}  // namespace
}  // namespace ppfc::app
