// The plant's rangefinder and the runtime skin: ranges against MuJoCo's
// own sensor, turned beams, a moved skin, spots, the range limit, and tiled
// skins.

#include "plant_test_support.hpp"

namespace ppfc::app {
namespace {

// ---- the rangefinder and the skin ----

TEST_F(PlantTest, RangefinderMeasuresDistanceToFlatSkin) {
  // a box skin, tilted and turned, under the tool; sensor at several offsets
  Isometry3d pose = box_pose_below_ready_tool();
  pose.rotate(Eigen::AngleAxisd(0.5, Vector3d::UnitZ()) *
              Eigen::AngleAxisd(0.08, Vector3d::UnitX()));
  const Vector3d top = pose.translation(), normal = pose.rotation().col(2);
  std::mt19937 rng(3);
  const RobotModel model = test::panda_model();
  int checked = 0;
  for (const Vector3d& offset :
       {Vector3d(0, 0, 0), Vector3d(0.03, 0, 0), Vector3d(0.02, -0.015, -0.01)}) {
    Plant plant = plant_with_skin(flat_box(), pose, offset);
    for (int k = 0; k < 20; ++k) {
      VectorXd q = test::panda_ready_pose();
      for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.08, 0.08);
      plant.reset(q);
      const Isometry3d tool = plant.tool_pose();
      // the site sits at offset in the tool frame and looks along the tool axis
      const Isometry3d sensor = plant.rangefinder_pose();
      ASSERT_TRUE(test::near_relative(sensor.translation(), tool * offset, 0, 1e-12, "site"));
      ASSERT_TRUE(test::near_relative(sensor.rotation(), tool.rotation(), 0, 1e-12, "axis"));
      const double expected = ray_plane(sensor.translation(), tool.rotation().col(2), top, normal);
      EXPECT_NEAR(plant.range(), expected, 1e-6) << "offset " << offset.transpose() << " k " << k;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 60);
}

TEST_F(PlantTest, RangeIsMuJoCoSensorData) {
  // the plant evaluates sensors on demand; MuJoCo's own pass gives the same
  Plant plant = plant_with_skin(open_bowl(), box_pose_below_ready_tool(), Vector3d(0.01, 0, 0));
  JointController controller = make_controller(plant);
  plant.reset(test::panda_ready_pose());
  controller.reset(plant.q(), plant.bias_forces());
  controller.set_velocity_command(VectorXd::Constant(7, 0.05));
  ModelPtr sensing(mj_copyModel(nullptr, plant.model()));
  sensing->opt.disableflags &= ~mjDSBL_SENSOR;
  DataPtr reference = make_data(sensing.get());
  const int adr = sensing->sensor_adr[mj_name2id(sensing.get(), mjOBJ_SENSOR, kRangefinderSensor)];
  for (int k = 0; k < 300; ++k) {
    step_robot(plant, controller);
    if (k % 30 != 0) continue;
    std::memcpy(reference->qpos, plant.data()->qpos, sizeof(mjtNum) * 7);
    mj_forward(sensing.get(), reference.get());
    EXPECT_EQ(plant.range(), reference->sensordata[adr]) << "step " << k;
    EXPECT_GT(plant.range(), 0.0);
  }
}

TEST_F(PlantTest, ATurnedBeamLooksAlongItsDirection) {
  // the sensor 15 mm beside the tip and 20 mm above it, aimed at the point
  // 0.8 mm below the tip: on a flat skin 0.8 mm below the tip, square to it,
  // the beam meets the skin there
  const Vector3d offset(0, 0.015, -0.02);
  const Vector3d direction = Vector3d(0, -0.015, 0.0208).normalized();
  SceneLayout layout;
  layout.rangefinder_offset = offset;
  layout.rangefinder_direction = direction;
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  forward_kinematics(model, test::panda_ready_pose(), kin);
  layout.skin_pose.linear() = kin.R;
  layout.skin_pose.translation() = kin.p + 0.8e-3 * kin.n;
  // the box's top is its frame's z = 0 and faces +z: turn it to face the nozzle
  layout.skin_pose.rotate(Eigen::AngleAxisd(M_PI, Vector3d::UnitX()));
  Plant plant(load_scene(scene_file(), binary_stl(flat_box()), layout));
  plant.reset(test::panda_ready_pose());
  const Isometry3d sensor = plant.rangefinder_pose();
  EXPECT_TRUE(
      test::near_relative(sensor.translation(), plant.tool_pose() * offset, 0, 1e-12, "site"));
  EXPECT_TRUE(test::near_relative(Vector3d(sensor.rotation().col(2)),
                                  Vector3d(plant.tool_pose().rotation() * direction), 0, 1e-12,
                                  "beam"));
  EXPECT_NEAR(plant.range(), std::sqrt(0.015 * 0.015 + 0.0208 * 0.0208), 1e-6);
}

TEST_F(PlantTest, AMovedSkinIsWhereMuJoCoPutsItsMocapBody) {
  // the moving patient's skin, a mocap body: after set_skin_offset the range
  // is MuJoCo's own sensor pass with the mocap body there, and the same as a
  // static skin placed there
  SceneLayout layout;
  layout.skin_pose = box_pose_below_ready_tool();
  layout.movable_skin = true;
  layout.rangefinder_offset = Vector3d(0.01, 0, 0);
  Plant plant(load_scene(scene_file(), binary_stl(open_bowl()), layout));
  plant.reset(test::panda_ready_pose());
  ModelPtr sensing(mj_copyModel(nullptr, plant.model()));
  sensing->opt.disableflags &= ~mjDSBL_SENSOR;
  DataPtr reference = make_data(sensing.get());
  const int adr = sensing->sensor_adr[mj_name2id(sensing.get(), mjOBJ_SENSOR, kRangefinderSensor)];
  const Vector3d rest = layout.skin_pose.translation();
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const Vector3d offset(test::uniform(rng, -2e-3, 2e-3), test::uniform(rng, -2e-3, 2e-3),
                          test::uniform(rng, -3e-3, 3e-3));
    plant.set_skin_offset(offset);
    std::memcpy(reference->qpos, plant.data()->qpos, sizeof(mjtNum) * 7);
    Eigen::Map<Vector3d>(reference->mocap_pos) = rest + offset;
    mj_forward(sensing.get(), reference.get());
    EXPECT_NEAR(plant.range(), reference->sensordata[adr], 1e-12)
        << "offset " << offset.transpose();
    Isometry3d moved = layout.skin_pose;
    moved.translation() += offset;
    Plant fixed = plant_with_skin(open_bowl(), moved, layout.rangefinder_offset);
    fixed.reset(test::panda_ready_pose());
    EXPECT_NEAR(plant.range(), fixed.range(), 1e-12);
  }
  // the offset survives a reset; a static skin refuses to move
  plant.reset(test::panda_ready_pose());
  EXPECT_NE(plant.skin_offset(), Vector3d::Zero());
  Plant still = plant_with_skin(open_bowl(), layout.skin_pose);
  EXPECT_THROW(still.set_skin_offset(Vector3d(1e-3, 0, 0)), Error);
}

TEST_F(PlantTest, ASpotAveragesTheRangeOverItsDisk) {
  // on a plane the spot reads the centre ray's range; over a bowl (a paraboloid
  // near its bottom) the mean of the disk, which the ring of rays gives exactly
  const Isometry3d pose = box_pose_below_ready_tool();
  Plant flat = plant_with_skin(flat_box(), pose);
  flat.reset(test::panda_ready_pose());
  EXPECT_NEAR(flat.spot_range(2e-3), flat.range(), 1e-9);
  EXPECT_EQ(flat.spot_range(0.0), flat.range());
  // a tilted plane: the ring's mean is still the centre's range
  Isometry3d tilted = pose;
  tilted.rotate(Eigen::AngleAxisd(0.3, Vector3d::UnitX()));
  Plant slope = plant_with_skin(flat_box(), tilted);
  slope.reset(test::panda_ready_pose());
  EXPECT_NEAR(slope.spot_range(4e-3), slope.range(), 1e-7);
}

TEST_F(PlantTest, RangefinderWithoutHitReturnsMinusOne) {
  Plant plant = plant_without_skin();
  // the ready pose with joint 6 turned so that the nozzle looks forward, level
  VectorXd q = test::panda_ready_pose();
  q(5) = M_PI;
  plant.reset(q);
  const Isometry3d tool = plant.tool_pose();
  ASSERT_GT(tool.rotation()(0, 2), 0.99) << "tool axis " << tool.rotation().col(2).transpose();
  ASSERT_GT(tool.translation().x(), 0.2);
  EXPECT_EQ(plant.range(), -1.0);
  // and looking down it sees the table
  plant.reset(test::panda_ready_pose());
  EXPECT_NEAR(plant.range(), plant.rangefinder_pose().translation().z(), 1e-9);
}

TEST_F(PlantTest, RangefinderDoesNotSeePrintHead) {
  // the sensor inside the barrel, looking through the cone and the needle
  const Vector3d inside(0, 0, -0.06);
  const Isometry3d pose = box_pose_below_ready_tool();
  Plant plant = plant_with_skin(flat_box(), pose, inside);
  plant.reset(test::panda_ready_pose());
  const Isometry3d sensor = plant.rangefinder_pose();
  const Vector3d axis = sensor.rotation().col(2);
  const double expected =
      ray_plane(sensor.translation(), axis, pose.translation(), pose.rotation().col(2));
  EXPECT_NEAR(plant.range(), expected, 1e-6);
  // the same ray, not excluding the print head's body, hits the print head
  int geom = -1;
  const double unexcluded = mj_ray(plant.model(), plant.data(), sensor.translation().data(),
                                   axis.data(), nullptr, 1, -1, &geom);
  ASSERT_GE(geom, 0);
  EXPECT_LT(unexcluded, 0.06);
  EXPECT_EQ(plant.model()->geom_bodyid[geom], mj_name2id(plant.model(), mjOBJ_BODY, "print_head"));
}

TEST_F(PlantTest, RayHitsInnerBottomOfConcaveSkin) {
  // an open bowl under the nozzle, its bottom 0.1 m below the tip and its
  // rim 0.06 m below: a convex hull would be hit at the rim
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  forward_kinematics(model, test::panda_ready_pose(), kin);
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = kin.p - Vector3d(0, 0, 0.1);
  const Vector3d offset(0.003, 0.002, 0);  // away from the centre vertex
  Plant plant = plant_with_skin(open_bowl(), pose, offset);
  plant.reset(test::panda_ready_pose());
  const Isometry3d sensor = plant.rangefinder_pose();
  const Vector3d axis = sensor.rotation().col(2);
  const double expected =
      ray_plane(sensor.translation(), axis, pose.translation(), Vector3d::UnitZ());
  ASSERT_NEAR(expected, 0.1, 1e-6);
  EXPECT_NEAR(plant.range(), expected, 1e-6);
  // mj_ray itself, from above the rim at a point over the wall's inside
  const Vector3d above = pose.translation() + Vector3d(0.03, 0.0, 0.2);
  const Vector3d down(0, 0, -1);
  int geom = -1;
  const double r =
      mj_ray(plant.model(), plant.data(), above.data(), down.data(), nullptr, 1, -1, &geom);
  ASSERT_GE(geom, 0);
  EXPECT_EQ(plant.model()->geom_bodyid[geom], mj_name2id(plant.model(), mjOBJ_BODY, kSkinName));
  // the wall at radius 0.03: s = 0.25, z = 0.04 s^2, faceted between rings
  EXPECT_GT(r, 0.2 - 0.04 * 0.3 * 0.3);
  EXPECT_LT(r, 0.2 - 0.04 * 0.2 * 0.2);
}

TEST_F(PlantTest, SkinIsVisibleAndPlaced) {
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = Vector3d(0.45, 0.01, 0.15);
  pose.rotate(Eigen::AngleAxisd(0.3, Vector3d::UnitZ()));
  Plant plant = plant_with_skin(flat_box(), pose);
  const mjModel* m = plant.model();
  const int b = mj_name2id(m, mjOBJ_BODY, kSkinName);
  ASSERT_GE(b, 0);
  ASSERT_EQ(m->body_geomnum[b], 1);  // 12 faces: one tile
  const int g = m->body_geomadr[b];
  EXPECT_EQ(m->geom_type[g], mjGEOM_MESH);
  EXPECT_EQ(m->geom_rgba[4 * g + 3], 1.0f);
  EXPECT_LE(m->geom_group[g], 2);   // drawn by default
  EXPECT_EQ(m->body_weldid[b], 0);  // static
  EXPECT_EQ(m->nmeshface, 12);
  // the body sits at the skin pose
  EXPECT_TRUE(test::near_relative(Eigen::Map<const Vector3d>(plant.data()->xpos + 3 * b),
                                  pose.translation(), 0, 1e-15, "skin position"));
  const Eigen::Matrix3d R =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(plant.data()->xmat + 9 * b);
  EXPECT_TRUE(test::near_relative(R, pose.rotation(), 0, 1e-15, "skin rotation"));
}

TEST_F(PlantTest, TiledSkinGivesTheSameRanges) {
  // a 30k-face skin as one mesh and in tiles: the same ranges, faster
  const TestMesh skin = wavy_cap(125);
  const std::string stl = binary_stl(skin);
  const Isometry3d pose = box_pose_below_ready_tool();
  Plant whole(load_scene(scene_file(), stl, pose, Vector3d::Zero(), 1 << 30));
  Plant tiled(load_scene(scene_file(), stl, pose, Vector3d::Zero()));
  const int skin_body = mj_name2id(tiled.model(), mjOBJ_BODY, kSkinName);
  EXPECT_EQ(whole.model()->nmesh, 1);
  EXPECT_GT(tiled.model()->nmesh, 50);
  EXPECT_EQ(tiled.model()->body_geomnum[skin_body], tiled.model()->nmesh);
  EXPECT_EQ(tiled.model()->nmeshface, static_cast<int>(skin.faces.size()));
  // MuJoCo's own sensor pass on the tiled model, every tile tested
  ModelPtr sensing(mj_copyModel(nullptr, tiled.model()));
  sensing->opt.disableflags &= ~mjDSBL_SENSOR;
  DataPtr reference = make_data(sensing.get());
  const int adr = sensing->sensor_adr[mj_name2id(sensing.get(), mjOBJ_SENSOR, kRangefinderSensor)];
  std::mt19937 rng(11);
  double time_whole = 0, time_tiled = 0;
  int hits = 0;
  for (int k = 0; k < 40; ++k) {
    VectorXd q = test::panda_ready_pose();
    for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.1, 0.1);
    whole.reset(q);
    tiled.reset(q);
    const auto t0 = std::chrono::steady_clock::now();
    const double r_whole = whole.range();
    const auto t1 = std::chrono::steady_clock::now();
    const double r_tiled = tiled.range();
    const auto t2 = std::chrono::steady_clock::now();
    time_whole += std::chrono::duration<double>(t1 - t0).count();
    time_tiled += std::chrono::duration<double>(t2 - t1).count();
    // MuJoCo recentres each mesh's float vertices: the rounding differs
    EXPECT_NEAR(r_tiled, r_whole, 2e-8) << "k " << k;
    // the tiles the ray skips are those mj_ray finds no hit on
    std::memcpy(reference->qpos, tiled.data()->qpos, sizeof(mjtNum) * 7);
    mj_forward(sensing.get(), reference.get());
    EXPECT_EQ(r_tiled, reference->sensordata[adr]) << "k " << k;
    hits += r_whole > 0 && r_whole < 0.2;
  }
  EXPECT_GT(hits, 30);
  std::printf("30k-face skin in %d tiles: range %.1f us per reading (one mesh: %.1f us)\n",
              tiled.model()->nmesh, time_tiled / 40 * 1e6, time_whole / 40 * 1e6);
}

TEST_F(PlantTest, TheRangeLimitDropsOnlyFartherHits) {
  const TestMesh skin = wavy_cap(60);
  Plant plant(
      load_scene(scene_file(), binary_stl(skin), box_pose_below_ready_tool(), Vector3d::Zero()));
  std::mt19937 rng(5);
  int hits = 0;
  for (int k = 0; k < 20; ++k) {
    VectorXd q = test::panda_ready_pose();
    for (int j = 0; j < 7; ++j) q(j) += test::uniform(rng, -0.1, 0.1);
    plant.reset(q);
    plant.set_range_limit(1e3);
    const double r = plant.range();
    if (r <= 0) continue;
    ++hits;
    plant.set_range_limit(r * (1 + 1e-9));
    EXPECT_EQ(plant.range(), r);
    plant.set_range_limit(r * (1 - 1e-9));
    EXPECT_EQ(plant.range(), -1.0);
  }
  EXPECT_GT(hits, 15);
  EXPECT_THROW(plant.set_range_limit(0.0), Error);
}

TEST_F(PlantTest, TilesKeepEveryFaceAndAvoidPlanarTiles) {
  // a box: its flat faces alone would be planar tiles, which MuJoCo rejects
  const std::string box = binary_stl(flat_box());
  for (int per_tile : {1, 2, 5, 400}) {
    const std::vector<std::string> tiles = split_stl_into_tiles(box, per_tile);
    std::size_t faces = 0;
    for (const std::string& t : tiles) faces += (t.size() - 84) / 50;
    EXPECT_EQ(faces, 12u) << per_tile;
    EXPECT_NO_THROW(
        load_scene(scene_file(), box, Isometry3d::Identity(), Vector3d::Zero(), per_tile))
        << per_tile;
  }
  EXPECT_THROW(split_stl_into_tiles("solid skin\nendsolid skin\n", 400), Error);
  EXPECT_THROW(split_stl_into_tiles(box.substr(0, box.size() - 10), 400), Error);
  EXPECT_THROW(split_stl_into_tiles(std::string(84, '\0'), 400), Error);
}

}  // namespace
}  // namespace ppfc::app
