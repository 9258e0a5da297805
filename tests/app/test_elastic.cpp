// Series-elastic joints: the scene's two hinges per joint, the plant's motor
// and link sides, the static deflection, one joint against the equations of
// a series-elastic joint, and the stability bounds of the springs and of the
// joint loop on the motors (in closed loop and the scenario's refusals:
// test_elastic_closed_loop.cpp).

#include "elastic_test_support.hpp"

namespace ppfc::app {
namespace {

// ---- the scene ----

TEST_F(Elastic, EachElasticJointBecomesTwoHingesOnItsOwnLine) {
  const std::string text = test::read_text(scene_file());
  const ModelPtr rigid = load_model(scene_file());
  const JointElasticity e{{0, 800, 0, 500, 0, 0, 0}, {0, 3, 0, 4, 0, 0, 0}, kFrankaInertia};
  const std::string edited = add_elastic_joints_to_mjcf(text, *rigid, e, scene_file());
  // MuJoCo's line numbers still point into the file
  EXPECT_EQ(std::count(edited.begin(), edited.end(), '\n'),
            std::count(text.begin(), text.end(), '\n'));
  const auto line_of = [&](const std::string& what) {
    const std::size_t at = edited.find(what);
    EXPECT_NE(at, std::string::npos) << what;
    return std::count(edited.begin(), edited.begin() + static_cast<long>(at), '\n');
  };
  EXPECT_EQ(line_of("name=\"panda_joint2_link\""), line_of("name=\"panda_joint2\""));
  EXPECT_EQ(line_of("name=\"panda_joint4_link\""), line_of("name=\"panda_joint4\""));

  const ModelPtr model = elastic_scene(e.stiffness, e.damping, e.motor_inertia);
  const mjModel* m = model.get();
  ASSERT_EQ(m->njnt, 9);
  ASSERT_EQ(m->nu, 7);
  const int link2 = mj_name2id(m, mjOBJ_JOINT, "panda_joint2_link");
  const int motor2 = mj_name2id(m, mjOBJ_JOINT, "panda_joint2");
  ASSERT_EQ(link2, motor2 + 1);
  EXPECT_EQ(m->jnt_bodyid[link2], m->jnt_bodyid[motor2]);
  EXPECT_EQ(m->jnt_stiffness[link2], 800.0);
  EXPECT_EQ(m->dof_damping[link2], 3.0);
  EXPECT_EQ(m->dof_armature[link2], 0.0);
  EXPECT_EQ(m->qpos_spring[link2], 0.0);
  EXPECT_FALSE(m->jnt_limited[link2]);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(m->jnt_axis[3 * link2 + c], m->jnt_axis[3 * motor2 + c]);
    EXPECT_EQ(m->jnt_pos[3 * link2 + c], m->jnt_pos[3 * motor2 + c]);
  }
  // the motor side keeps its range, its motor and its damping; the motor's inertia is its armature
  EXPECT_TRUE(m->jnt_limited[motor2]);
  EXPECT_EQ(m->jnt_range[2 * motor2 + 1], 1.7628);
  EXPECT_EQ(m->actuator_trnid[2 * 1], motor2);
  EXPECT_EQ(m->dof_damping[motor2], 1.0);
  EXPECT_EQ(m->dof_armature[motor2], kFrankaInertia[1]);
  EXPECT_EQ(m->jnt_stiffness[motor2], 0.0);
  // a rigid joint's motor inertia too
  const int motor1 = mj_name2id(m, mjOBJ_JOINT, "panda_joint1");
  EXPECT_EQ(m->dof_armature[motor1], kFrankaInertia[0]);

  const ModelAxes axes = model_axes(*m);
  EXPECT_EQ(axes.motor_dof, (std::vector<int>{0, 1, 3, 4, 6, 7, 8}));
  EXPECT_EQ(axes.link_dof, (std::vector<int>{-1, 2, -1, 5, -1, -1, -1}));
}

TEST_F(Elastic, AMotorInertiaAloneSetsTheRigidJointsArmature) {
  const ModelPtr model = elastic_scene({0.0}, {0.0}, {0.3});
  ASSERT_EQ(model->njnt, 7);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(model->dof_armature[j], 0.3) << j;
  Plant plant(elastic_scene({0.0}, {0.0}, {0.3}));
  EXPECT_FALSE(plant.elastic());
  const ModelPtr as_written = elastic_scene({0.0}, {0.0}, {});
  for (int j = 0; j < 7; ++j) EXPECT_EQ(as_written->dof_armature[j], 0.1) << j;
}

TEST_F(Elastic, TheSceneRefusesListsThatFitNoJoints) {
  const std::string wrong = test::error_of([] { elastic_scene({1e3, 1e3, 1e3}, {0.0}, {}); });
  EXPECT_NE(wrong.find("3 joint stiffness values for 7 actuated joints"), std::string::npos)
      << wrong;
  EXPECT_NE(wrong.find("panda_printhead.xml"), std::string::npos) << wrong;
  const std::string negative = test::error_of([] { elastic_scene({1e3}, {-1.0}, {}); });
  EXPECT_NE(negative.find("joint damping -1"), std::string::npos) << negative;
}

// ---- the plant ----

TEST_F(Elastic, TheLoopSeesTheRigidModelAtTheLinkSide) {
  // the motor hinges' block of the mass matrix and their bias forces are the
  // rigid arm's (with the motors' inertia) at the link angles and velocities
  const unsigned seed = 5;
  std::mt19937 rng(seed);
  const RobotModel model = test::panda_model();
  Plant elastic(elastic_scene(kNominalStiffness, {2.0}, kFrankaInertia));
  Plant rigid(elastic_scene({0.0}, {0.0}, kFrankaInertia));
  ASSERT_TRUE(elastic.elastic());
  ASSERT_EQ(elastic.dof(), 7);
  ASSERT_EQ(elastic.model()->nv, 14);
  EXPECT_EQ(elastic.stiffness(), Eigen::Map<const VectorXd>(kNominalStiffness.data(), 7));
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = test::random_configuration(model, rng);
    VectorXd qd(7);
    for (int j = 0; j < 7; ++j) qd(j) = test::uniform(rng, -1.0, 1.0);
    elastic.reset(q, qd);
    rigid.reset(q, qd);
    const std::string at = "seed " + std::to_string(seed) + " trial " + std::to_string(trial);
    EXPECT_TRUE(test::near_relative(elastic.q(), q, 0, 1e-15, at + " q"));
    EXPECT_TRUE(test::near_relative(elastic.qd(), qd, 0, 0, at + " qd"));
    EXPECT_TRUE(test::near_relative(elastic.motor_qd(), qd, 0, 0, at + " motor qd"));
    EXPECT_TRUE(test::near_relative(elastic.mass_matrix(), rigid.mass_matrix(), 1e-12, 1e-14,
                                    at + " mass matrix"));
    EXPECT_TRUE(test::near_relative(elastic.bias_forces(), rigid.bias_forces(), 1e-12, 1e-12,
                                    at + " bias forces"));
  }
  EXPECT_NE(test::error_of([&] {
              elastic.set_state(VectorXd::Zero(7), VectorXd::Zero(7), 0.0);
            }).find("series-elastic"),
            std::string::npos);
}

TEST_F(Elastic, AfterResetBothSidesAreAtRestInEquilibrium) {
  // the nominal springs, friction on, the joint loop holding random poses for 1 s
  const unsigned seed = 11;
  std::mt19937 rng(seed);
  const RobotModel model = test::panda_model();
  Plant plant(elastic_scene(kNominalStiffness, {0.0}, kFrankaInertia));
  ASSERT_TRUE(plant.friction_enabled());
  JointController loop = joint_loop(plant);
  double worst_link = 0, worst_motor = 0, worst_rate = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q0 = test::random_configuration(model, rng);
    plant.reset(q0);
    const VectorXd motor0 = plant.motor_q();
    // the spring holds the link against gravity: -k (q - theta) = g(q) at the link's angles
    const VectorXd deflection = motor0 - plant.q();
    EXPECT_TRUE(test::near_relative(deflection.cwiseProduct(plant.stiffness()), plant.bias_forces(),
                                    1e-9, 1e-9, "static deflection"));
    loop.reset(plant.motor_q(), plant.bias_forces());
    for (int k = 0; k < 1000; ++k) step_robot(plant, loop);
    worst_link = std::max(worst_link, (plant.q() - q0).cwiseAbs().maxCoeff());
    worst_motor = std::max(worst_motor, (plant.motor_q() - motor0).cwiseAbs().maxCoeff());
    worst_rate = std::max(worst_rate, plant.qd().cwiseAbs().maxCoeff());
    EXPECT_EQ(loop.clip_counts().torque, 0) << "seed " << seed << " trial " << trial;
    EXPECT_NEAR(plant.time(), 1.0, 1e-9);
  }
  std::printf("held 1 s: link moved %.3g rad, motor %.3g rad, speed at most %.3g rad/s\n",
              worst_link, worst_motor, worst_rate);
  // measured: 0 to rounding (1e-16); the rigid arm's own test allows 1e-4
  EXPECT_LT(worst_link, 1e-12);
  EXPECT_LT(worst_motor, 1e-12);
  EXPECT_LT(worst_rate, 1e-12);
}

TEST_F(Elastic, ASoftJointDeflectsByItsGravityTorqueOverK) {
  // k = 500 Nm/rad on joint 2 with a damper; the loop moves the arm from the
  // ready pose by 0.2 rad on joint 2 and 0.3 rad on joint 4, then holds it
  const double k = 500.0;
  std::vector<double> stiffness(7, 0.0);
  stiffness[1] = k;
  Plant plant(elastic_scene(stiffness, {10.0}, kFrankaInertia));
  plant.reset(test::panda_ready_pose());
  JointController loop = joint_loop(plant);
  loop.reset(plant.motor_q(), plant.bias_forces());
  VectorXd cmd = VectorXd::Zero(7);
  cmd(1) = 0.2;
  cmd(3) = 0.3;
  loop.set_velocity_command(cmd);
  for (int i = 0; i < 1000; ++i) step_robot(plant, loop);
  loop.set_velocity_command(VectorXd::Zero(7));
  for (int i = 0; i < 4000; ++i) step_robot(plant, loop);
  ASSERT_LT(plant.qd().cwiseAbs().maxCoeff(), 1e-4);

  // the gravity torque at the same link angles, from the rigid scene
  Plant rigid(load_scene(scene_file(), "", SceneLayout{}));
  rigid.reset(plant.q());
  const double gravity = rigid.bias_forces()(1);
  const double deflection = plant.motor_q()(1) - plant.q()(1);
  std::printf(
      "joint 2: gravity torque %.4f Nm over k %.6f rad, deflection %.6f rad (%.2g %% off)\n",
      gravity, gravity / k, deflection, 100 * std::abs(deflection * k / gravity - 1));
  ASSERT_GT(std::abs(gravity), 5.0);  // a pose that loads the joint
  EXPECT_NEAR(deflection, gravity / k, 0.05 * std::abs(gravity / k));
  EXPECT_NEAR(plant.motor_q()(3) - plant.q()(3), 0.0, 0.0);  // a rigid joint
}

// one elastic joint: a pendulum about y with its centre of mass l along x
constexpr double kMass = 2.0, kArm = 0.3, kInertiaYY = 0.02;  // kg, m, kg m^2 about the com
constexpr double kMotorInertia = 0.2, kMotorDamping = 0.5;    // kg m^2, Nm s/rad
constexpr double kSpring = 200.0, kDamper = 0.3;              // Nm/rad, Nm s/rad
constexpr double kGravity = 9.81;

const char* kOneJointMjcf = R"(<mujoco model="one_elastic_joint">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"><flag contact="disable"/></option>
  <worldbody>
    <body name="link">
      <inertial pos="0.3 0 0" mass="2" diaginertia="0.01 0.02 0.02"/>
      <joint name="j" type="hinge" axis="0 1 0" armature="0.2" damping="0.5"
             limited="true" range="-3 3"/>
      <site name="nozzle" pos="0.3 0 0"/>
      <site name="rangefinder" pos="0.3 0 0.01"/>
    </body>
  </worldbody>
  <actuator><motor name="m" joint="j" ctrllimited="true" ctrlrange="-100 100" gear="1"/></actuator>
  <sensor><rangefinder name="range" site="rangefinder"/></sensor>
</mujoco>
)";

// the series-elastic joint's equations, state (theta, theta', q, q'):
//   J theta'' = tau - b_m theta' - k (theta - q) - b (theta' - q')
//   I q''     = k (theta - q) + b (theta' - q') + m g l cos q
Eigen::Vector4d series_elastic_rate(const Eigen::Vector4d& x, double tau) {
  const double spring = kSpring * (x(0) - x(2)) + kDamper * (x(1) - x(3));
  const double inertia = kInertiaYY + kMass * kArm * kArm;
  return {x(1), (tau - kMotorDamping * x(1) - spring) / kMotorInertia, x(3),
          (spring + kMass * kGravity * kArm * std::cos(x(2))) / inertia};
}

// the plant over 2 s at step dt against RK4 of the equations (the torque
// held over each step as the plant holds it, 100 RK4 steps per step):
// the largest link-side difference
double one_joint_error(double dt) {
  const std::filesystem::path dir = test::fresh_dir("elastic", "one_joint");
  const std::string file = (dir / "one_joint.xml").string();
  std::ofstream(file) << kOneJointMjcf;
  SceneLayout layout;
  layout.elasticity = {{kSpring}, {kDamper}, {}};
  ModelPtr model = load_scene(file, "", layout);
  model->opt.timestep = dt;
  GazFriction none;
  none.a = none.alpha = none.phi = VectorXd::Zero(1);
  Plant plant(std::move(model), none);
  plant.set_friction_enabled(false);
  plant.reset(VectorXd::Constant(1, 0.4));
  const double hold = plant.bias_forces()(0);
  Eigen::Vector4d x(plant.motor_q()(0), 0.0, plant.q()(0), 0.0);
  // at rest in equilibrium at the start
  EXPECT_NEAR(series_elastic_rate(x, hold).norm(), 0.0, 1e-12);
  double worst = 0;
  const int substeps = 100;
  const double h = dt / substeps;
  for (int i = 0; i < static_cast<int>(std::lround(2.0 / dt)); ++i) {
    const double tau = hold + 3.0 * std::sin(5.0 * i * dt);
    plant.step(VectorXd::Constant(1, tau));
    for (int s = 0; s < substeps; ++s) {
      const Eigen::Vector4d k1 = series_elastic_rate(x, tau);
      const Eigen::Vector4d k2 = series_elastic_rate(x + 0.5 * h * k1, tau);
      const Eigen::Vector4d k3 = series_elastic_rate(x + 0.5 * h * k2, tau);
      const Eigen::Vector4d k4 = series_elastic_rate(x + h * k3, tau);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    worst = std::max(worst, std::abs(plant.q()(0) - x(2)));
    worst = std::max(worst, std::abs(plant.motor_q()(0) - x(0)));
  }
  return worst;
}

TEST_F(Elastic, OneJointFollowsTheEquationsOfASeriesElasticJoint) {
  // MuJoCo's Euler is first order: the difference to the equations' solution
  // shrinks tenfold with a tenfold smaller step, so it is the integrator's
  // error and nothing else (a model error would stay)
  const double coarse = one_joint_error(1e-3), fine = one_joint_error(1e-4);
  std::printf("one joint: largest difference %.3g rad at 1 ms, %.3g rad at 0.1 ms\n", coarse, fine);
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_LT(coarse / fine, 12.0);
  // measured: 1.7e-3 and 1.7e-4 rad
  EXPECT_LT(fine, 5e-4);
}

// ---- the stability bounds ----

TEST_F(Elastic, TheSpringBoundIsTheDiscreteStabilityLimit) {
  // joint 7 alone in the ready pose, open loop (the static torque held, one
  // small kick): stable just below w dt = 2, diverging just above
  const double dt = 1e-3;
  std::vector<double> stiffness(7, 0.0);
  stiffness[6] = 1.0;
  Plant unit(elastic_scene(stiffness, {0.0}, {}));
  unit.reset(test::panda_ready_pose());
  const double critical = std::pow(2.0 / dt / fastest_spring_rate(unit), 2);  // w^2 = k lambda
  const auto diverges = [&](double k) {
    stiffness[6] = k;
    Plant plant(elastic_scene(stiffness, {0.0}, {}));
    plant.set_friction_enabled(false);
    plant.reset(test::panda_ready_pose());
    VectorXd tau = plant.bias_forces();
    tau(6) += 1e-3;
    plant.step(tau);
    tau(6) -= 1e-3;
    for (int i = 0; i < 2000; ++i) {
      plant.step(tau);
      if (!plant.healthy() || !(std::abs(plant.motor_q()(6) - plant.q()(6)) < 1e-3)) return true;
    }
    return false;
  };
  std::printf("joint 7 alone: critical stiffness %.4g Nm/rad at 1 ms\n", critical);
  EXPECT_FALSE(diverges(0.97 * critical));
  EXPECT_TRUE(diverges(1.03 * critical));
  // what the scenario accepts at 1 ms: below it, by the margin squared, over every pose
  const ElasticModes modes = elastic_modes(*elastic_scene(stiffness, {0.0}, {}), 256);
  const double accepted = std::pow(max_spring_rate(dt) / modes.spring_rate, 2) * stiffness[6];
  EXPECT_EQ(modes.spring_axis, 6);
  EXPECT_LT(accepted, kSpringMargin * kSpringMargin * critical);
  EXPECT_GT(accepted, 0.9 * kSpringMargin * kSpringMargin * critical);
}

TEST_F(Elastic, TheMotorLoopBoundIsTheDiscreteStabilityLimit) {
  // every joint elastic on the scene's 0.1 kg m^2 motors: the loop's mass
  // matrix is mu times the motors' inertia, mu the largest eigenvalue of
  // J^-1 M at the pose; the loop holds the ready pose below its bound and
  // rings into the torque limits above it
  const double dt = 1e-3;
  Plant plant(elastic_scene({1e3}, {0.0}, {}));
  plant.reset(test::panda_ready_pose());
  const VectorXd motors = VectorXd::Constant(7, 0.1);
  const MatrixXd gain = motors.cwiseInverse().asDiagonal() * plant.mass_matrix();
  const double mu = Eigen::EigenSolver<MatrixXd>(gain).eigenvalues().real().maxCoeff();
  const double limit_hz = max_motor_loop_bandwidth_hz(1.0, dt, mu) / kJointLoopMargin;
  const auto rings = [&](double hz) {
    plant.reset(test::panda_ready_pose());
    JointController loop = joint_loop(plant, hz);
    loop.reset(plant.motor_q(), plant.bias_forces());
    for (int i = 0; i < 2000; ++i) step_robot(plant, loop);
    return loop.clip_counts().torque > 0;
  };
  std::printf("ready pose: mu %.2f, the loop's limit %.2f Hz\n", mu, limit_hz);
  EXPECT_FALSE(rings(0.9 * limit_hz));
  EXPECT_TRUE(rings(1.1 * limit_hz));
  // the poses the scenario's check samples include worse ones than this
  EXPECT_GE(elastic_modes(*plant.model(), 256).motor_gain, mu);
}

}  // namespace
}  // namespace ppfc::app
