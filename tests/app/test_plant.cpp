// The MuJoCo plant: the hand-written MJCF against the URDF and docs/panda.md,
// its physics and friction, gravity compensation, loading errors, and the
// physics rate (the joint loop: test_joint_loop.cpp; the rangefinder and the
// skin: test_plant_rangefinder.cpp).

#include "plant_test_support.hpp"
#include "temp_files.hpp"

namespace ppfc::app {
namespace {

// the links' inertials of docs/panda.md
struct LinkInertial {
  const char* body;
  double mass;
  std::array<double, 3> com;
  std::array<double, 6> inertia;  // ixx iyy izz ixy ixz iyz
};

const std::array<LinkInertial, 8> kInertials = {{
    {"link0",
     0.629769,
     {-0.041018, -0.00014, 0.049974},
     {0.00315, 0.00388, 0.004285, 8.2904e-7, 0.00015, 8.2299e-6}},
    {"link1",
     4.970684,
     {0.003875, 0.002081, -0.04762},
     {0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169}},
    {"link2",
     0.646926,
     {-0.003141, -0.02872, 0.003495},
     {0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704}},
    {"link3",
     3.228604,
     {0.027518, 0.039252, -0.066502},
     {0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805}},
    {"link4",
     3.587895,
     {-0.05317, 0.104419, 0.027454},
     {0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641}},
    {"link5",
     1.225946,
     {-0.011953, 0.041065, -0.038437},
     {0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229}},
    {"link6",
     1.666555,
     {0.060149, -0.014117, -0.010517},
     {0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341}},
    {"link7",
     0.735522,
     {0.010517, -0.004252, 0.061597},
     {0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741}},
}};

// ---- the model against the URDF and docs/panda.md ----

TEST_F(PlantTest, ToolPoseMatchesUrdfKinematics) {
  const unsigned seed = 20240611;
  std::mt19937 rng(seed);
  const RobotModel model = test::panda_model();
  Kinematics kin(model.dof());
  Plant plant = plant_without_skin();
  double worst_p = 0, worst_r = 0;
  for (int sample = 0; sample < 200; ++sample) {
    const VectorXd q = test::random_configuration(model, rng, 0.0);
    plant.reset(q);
    forward_kinematics(model, q, kin);
    const Isometry3d tool = plant.tool_pose();
    worst_p = std::max(worst_p, (tool.translation() - kin.p).cwiseAbs().maxCoeff());
    worst_r = std::max(worst_r, (tool.rotation() - kin.R).cwiseAbs().maxCoeff());
    ASSERT_TRUE(test::near_relative(tool.translation(), kin.p, 0, 1e-9,
                                    "position, seed " + std::to_string(seed)));
    ASSERT_TRUE(test::near_relative(tool.rotation(), kin.R, 0, 1e-9,
                                    "rotation, seed " + std::to_string(seed)));
  }
  std::printf("MJCF vs URDF over 200 poses: max |dp| %.3g m, max |dR| %.3g\n", worst_p, worst_r);
}

TEST_F(PlantTest, FlangeCheckValue) {
  Plant plant = plant_without_skin();
  plant.reset(test::panda_ready_pose());
  const int flange = mj_name2id(plant.model(), mjOBJ_BODY, "flange");
  ASSERT_GE(flange, 0);
  const Eigen::Map<const Vector3d> p(plant.data()->xpos + 3 * flange);
  EXPECT_TRUE(test::near_relative(p, Vector3d(0.3069, 0, 0.5903), 0, 1e-4, "flange"));
  EXPECT_NEAR(plant.data()->xmat[9 * flange + 8], -1.0, 1e-12);  // z axis down
  // the nozzle 0.12 m further along it
  EXPECT_NEAR(plant.tool_pose().translation().z(), p.z() - 0.12, 1e-12);
}

TEST_F(PlantTest, LimitsMatchPandaFacts) {
  Plant plant = plant_without_skin();
  const RobotModel urdf = test::panda_model();
  const mjModel* m = plant.model();
  ASSERT_EQ(plant.dof(), 7);
  for (int j = 0; j < 7; ++j) {
    const std::string name = "panda_joint" + std::to_string(j + 1);
    EXPECT_EQ(mj_id2name(m, mjOBJ_JOINT, j), name);
    EXPECT_TRUE(m->jnt_limited[j]) << name;
    EXPECT_EQ(m->jnt_range[2 * j], kQMin[j]) << name;
    EXPECT_EQ(m->jnt_range[2 * j + 1], kQMax[j]) << name;
    EXPECT_EQ(plant.q_min()(j), kQMin[j]) << name;
    EXPECT_EQ(plant.q_max()(j), kQMax[j]) << name;
    EXPECT_EQ(plant.torque_limits()(j), kTauMax[j]) << name;
    EXPECT_EQ(m->actuator_ctrlrange[2 * j], -kTauMax[j]) << name;
    EXPECT_TRUE(m->actuator_ctrllimited[j]) << name;
    ASSERT_EQ(plant.velocity_limits().size(), 7);
    EXPECT_EQ(plant.velocity_limits()(j), kQdMax[j]) << name;
    ASSERT_EQ(plant.acceleration_limits().size(), 7);
    EXPECT_EQ(plant.acceleration_limits()(j), kQddMax[j]) << name;
    ASSERT_EQ(plant.jerk_limits().size(), 7);
    EXPECT_EQ(plant.jerk_limits()(j), kJerkMax[j]) << name;
    // and the controller's URDF agrees
    EXPECT_EQ(urdf.q_min()(j), kQMin[j]) << name;
    EXPECT_EQ(urdf.q_max()(j), kQMax[j]) << name;
    EXPECT_EQ(urdf.qd_max()(j), kQdMax[j]) << name;
  }
  EXPECT_EQ(plant.torque_rate_limit(), 1000.0);
}

TEST_F(PlantTest, MassesAndInertiasMatchPandaFacts) {
  Plant plant = plant_without_skin();
  const mjModel* m = plant.model();
  double worst = 0;
  for (const LinkInertial& link : kInertials) {
    const int b = mj_name2id(m, mjOBJ_BODY, link.body);
    ASSERT_GE(b, 0) << link.body;
    EXPECT_EQ(m->body_mass[b], link.mass) << link.body;
    const Vector3d com(link.com[0], link.com[1], link.com[2]);
    EXPECT_TRUE(test::near_relative(Eigen::Map<const Vector3d>(m->body_ipos + 3 * b), com, 0, 1e-15,
                                    link.body));
    // MuJoCo keeps the principal moments and axes: rebuild the full tensor
    const double* iq = m->body_iquat + 4 * b;
    const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).toRotationMatrix();
    const Vector3d moments = Eigen::Map<const Vector3d>(m->body_inertia + 3 * b);
    const Eigen::Matrix3d full = R * moments.asDiagonal() * R.transpose();
    const auto& i = link.inertia;
    Eigen::Matrix3d expected;
    expected << i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2];
    // the principal moments are exact to rounding, but MuJoCo 2.2's mju_eig3
    // stops iterating with the principal axes up to ~1e-6 rad off, so the
    // rebuilt tensor keeps about 6 digits of the largest moment (measured
    // 6.5e-7 on link1, i.e. 4.6e-7 kg m^2: nothing next to the 0.1 armature)
    Vector3d exact = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(expected).eigenvalues();
    Vector3d sorted = moments;
    std::sort(sorted.data(), sorted.data() + 3);
    const double scale = exact.maxCoeff();
    EXPECT_TRUE(test::near_relative(sorted, exact, 0, 1e-12 * scale, link.body));
    worst = std::max(worst, (full - expected).cwiseAbs().maxCoeff() / scale);
    EXPECT_TRUE(test::near_relative(full, expected, 0, 2e-6 * scale, link.body));
  }
  std::printf("rebuilt inertia tensors: max error %.3g of the largest moment\n", worst);
}

TEST_F(PlantTest, JointsAndPhysicsOptions) {
  Plant plant = plant_without_skin();
  const mjModel* m = plant.model();
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(m->dof_armature[j], 0.1);
    EXPECT_EQ(m->dof_damping[j], 1.0);
    EXPECT_EQ(m->dof_frictionloss[j], 0.0);  // friction comes from the plant
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(test::near_relative(Eigen::Map<const Vector3d>(m->jnt_axis + 3 * j),
                                    Vector3d::UnitZ(), 0, 0, "axis"));
  }
  EXPECT_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_EQ(m->opt.gravity[2], -9.81);
  EXPECT_TRUE(m->opt.disableflags & mjDSBL_CONTACT);  // nothing may collide
  for (const char* camera : {"closeup", "wide"}) {
    EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, camera), 0) << camera;
  }
}

TEST_F(PlantTest, NothingCollidesWithTheArmOrTheSkin) {
  Plant plant = plant_with_skin(flat_box(), box_pose_below_ready_tool());
  const mjModel* m = plant.model();
  const int table = mj_name2id(m, mjOBJ_GEOM, "table");
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == table || g == floor) continue;
    EXPECT_EQ(m->geom_contype[g], 0) << mj_id2name(m, mjOBJ_GEOM, g);
    EXPECT_EQ(m->geom_conaffinity[g], 0) << mj_id2name(m, mjOBJ_GEOM, g);
  }
  // even with the nozzle pushed into the skin
  plant.reset(test::panda_ready_pose());
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    plant.reset(test::random_configuration(test::panda_model(), rng));
    EXPECT_EQ(plant.data()->ncon, 0);
  }
}

// ---- dynamics ----

TEST_F(PlantTest, StepMatchesMjStep) {
  // the plant's mj_step2/mj_step1 split, without the geoms' poses, against
  // MuJoCo's own mj_step on the whole model (skin tiles included): the same
  // trajectory to the bit, and the geoms where mj_step puts them once range()
  // has been read
  Plant plant = plant_with_skin(flat_box(), box_pose_below_ready_tool());
  plant.set_friction_enabled(false);
  plant.reset(test::panda_ready_pose());
  DataPtr reference = make_data(plant.model());
  std::memcpy(reference->qpos, plant.data()->qpos, sizeof(mjtNum) * 7);
  mj_forward(plant.model(), reference.get());
  VectorXd tau(7);
  for (int k = 0; k < 200; ++k) {
    for (int j = 0; j < 7; ++j) tau(j) = plant.bias_forces()(j) + 0.5 * std::sin(0.01 * k + j);
    for (int j = 0; j < 7; ++j) reference->ctrl[j] = tau(j);
    plant.step(tau);
    mj_step(plant.model(), reference.get());
  }
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(plant.q()(j), reference->qpos[j]) << j;
    EXPECT_EQ(plant.qd()(j), reference->qvel[j]) << j;
  }
  EXPECT_EQ(plant.time(), reference->time);
  plant.range();
  mj_forward(plant.model(), reference.get());  // mj_step's poses are of the state before it
  const mjModel* m = plant.model();
  ASSERT_GT(m->ngeom, 20);
  for (int k = 0; k < 3 * m->ngeom; ++k) {
    EXPECT_EQ(plant.data()->geom_xpos[k], reference->geom_xpos[k]) << k;
  }
}

TEST_F(PlantTest, GazFrictionOpposesMotion) {
  const GazFriction f = panda_friction();
  VectorXd tau_f(7);
  friction_torque(f, VectorXd::Zero(7), tau_f);
  EXPECT_TRUE(test::near_relative(tau_f, VectorXd::Zero(7), 0, 1e-15, "at rest"));
  friction_torque(f, VectorXd::Constant(7, 1.0), tau_f);
  for (int j = 0; j < 7; ++j) {
    const double expected = -f.a(j) / (1 + std::exp(-f.alpha(j) * f.phi(j))) +
                            f.a(j) / (1 + std::exp(-f.alpha(j) * (1.0 + f.phi(j))));
    EXPECT_NEAR(tau_f(j), expected, 1e-15);
    EXPECT_GT(tau_f(j), 0.0);
  }
  // a joint coasting with friction on stops sooner than without
  double coast[2];
  for (bool on : {false, true}) {
    Plant plant = plant_without_skin();
    plant.set_friction_enabled(on);
    VectorXd qd = VectorXd::Zero(7);
    qd(6) = 1.0;
    plant.reset(test::panda_ready_pose(), qd);
    for (int k = 0; k < 50; ++k) plant.step(plant.bias_forces());
    coast[on] = plant.qd()(6);
  }
  EXPECT_LT(coast[1], coast[0] - 0.05);
}

TEST_F(PlantTest, GravityCompensationHoldsRandomPoses) {
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  const RobotModel model = test::panda_model();
  Plant plant = plant_without_skin();
  ASSERT_TRUE(plant.friction_enabled());
  JointController controller = make_controller(plant);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q0 = test::random_configuration(model, rng);
    plant.reset(q0);
    controller.reset(q0, plant.bias_forces());
    for (int k = 0; k < 1000; ++k) step_robot(plant, controller);
    const double drift = (plant.q() - q0).cwiseAbs().maxCoeff();
    EXPECT_LT(drift, 1e-4) << "seed " << seed << " trial " << trial;
    EXPECT_EQ(controller.clip_counts().torque, 0);
    EXPECT_NEAR(plant.time(), 1.0, 1e-9);
  }
}

// ---- loading errors ----

TEST_F(PlantTest, MissingFileIsNamed) {
  const std::string missing = "/nonexistent/dir/scene.xml";
  for (int use_scene : {0, 1}) {
    try {
      if (use_scene) {
        load_scene(missing, binary_stl(flat_box()), Isometry3d::Identity(), Vector3d::Zero());
      } else {
        load_model(missing);
      }
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
  }
}

TEST_F(PlantTest, BrokenXmlGivesMuJoCoMessageAndFile) {
  const std::string file = test::temp_file("plant", "broken_scene.xml");
  {
    std::ofstream out(file);
    out << "<mujoco>\n  <worldbody>\n    <body name=\"a\">\n  </worldbody>\n</mujoco>\n";
  }
  try {
    load_model(file);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    std::printf("broken XML: %s\n", what.c_str());
    EXPECT_NE(what.find(file), std::string::npos) << what;
    EXPECT_NE(what.find("XML_ERROR_MISMATCHED_ELEMENT"), std::string::npos) << what;  // MuJoCo's
  }
  // compile errors in text, e.g. an unknown mesh, name the source as well
  try {
    load_model_from_string(
        "<mujoco><worldbody><geom type=\"mesh\" mesh=\"none\"/></worldbody></mujoco>",
        "inline_scene.xml");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("inline_scene.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("none"), std::string::npos) << what;
  }
  // a scene file without </worldbody>
  try {
    load_scene(file, binary_stl(flat_box()), Isometry3d::Identity(), Vector3d::Zero());
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

TEST_F(PlantTest, PlanarSkinIsRejectedWithHint) {
  TestMesh square;
  square.vertices = {{-0.1f, -0.1f, 0}, {0.1f, -0.1f, 0}, {0.1f, 0.1f, 0}, {-0.1f, 0.1f, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  try {
    load_scene(scene_file(), binary_stl(square), Isometry3d::Identity(), Vector3d::Zero());
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("planar"), std::string::npos) << what;
    EXPECT_NE(what.find(scene_file()), std::string::npos) << what;
  }
}

TEST_F(PlantTest, MuJoCoErrorsBecomePpfcErrors) {
  Plant plant = plant_without_skin();
  // a real engine error: more stack than mjData has
  EXPECT_THROW(mj_stackAlloc(plant.data(), 1 << 30), Error);
  EXPECT_THROW(mju_error("boom"), Error);
  const long before = mujoco_warning_count();
  mju_warning("a test warning");
  EXPECT_EQ(mujoco_warning_count(), before + 1);
  // the data is still usable
  plant.reset(test::panda_ready_pose());
  plant.step(plant.bias_forces());
  EXPECT_TRUE(plant.healthy());
}

// ---- speed (printed, not asserted) ----

TEST_F(PlantTest, PhysicsStepsPerSecond) {
  // a 30k-face skin under the tool, the rangefinder read at 100 Hz
  Plant plant = plant_with_skin(wavy_cap(125), box_pose_below_ready_tool());
  JointController controller = make_controller(plant);
  plant.reset(test::panda_ready_pose());
  controller.reset(plant.q(), plant.bias_forces());
  controller.set_velocity_command(VectorXd::Constant(7, 0.02));
  const int steps = 20000;
  double sum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    step_robot(plant, controller);
    if (k % 10 == 0) sum += plant.range();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("physics + joint loop + 100 Hz range: %.0f steps/s (%.0fx real time at 1 kHz)\n",
              steps / seconds, steps / seconds * plant.timestep());
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_TRUE(plant.healthy());
}

}  // namespace
}  // namespace ppfc::app
