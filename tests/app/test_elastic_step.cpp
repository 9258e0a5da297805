// The elastic plant's own physics step (sim/elastic_step.cpp) against
// MuJoCo's: mj_step2 then mj_step1 on the same two-hinge model, with and
// without the rigid arm that gives its dynamics, away from the joint limits
// and into one; and a rigid arm that is not the model's is refused.

#include <cstring>

#include "elastic_test_support.hpp"

namespace ppfc::app {
namespace {

// MuJoCo's own steps of plant's model from plant's state, torques tau_of(k)
struct MuJoCoSteps {
  ModelPtr model;
  DataPtr data;
  explicit MuJoCoSteps(const Plant& plant) : model(mj_copyModel(nullptr, plant.model())) {
    data = make_data(model.get());
    std::memcpy(data->qpos, plant.data()->qpos, sizeof(mjtNum) * model->nq);
    std::memcpy(data->qvel, plant.data()->qvel, sizeof(mjtNum) * model->nv);
    mj_forward(model.get(), data.get());
  }
  void step(const VectorXd& tau) {
    Eigen::Map<VectorXd>(data->ctrl, model->nu) = tau;
    mj_step2(model.get(), data.get());
    mj_step1(model.get(), data.get());
  }
};

ModelPtr rigid_arm() { return load_scene(scene_file(), "", SceneLayout{}); }

// the largest difference of the plant's qpos and qvel from MuJoCo's over
// `steps` steps of torques bias + amplitude * sin(...)
double largest_difference(Plant& plant, double amplitude, int steps, bool& hit_limit) {
  plant.set_friction_enabled(false);
  const RobotModel robot = test::panda_model();
  VectorXd q0 = test::panda_ready_pose();
  plant.reset(q0);
  MuJoCoSteps reference(plant);
  double worst = 0;
  hit_limit = false;
  for (int k = 0; k < steps; ++k) {
    VectorXd tau = plant.bias_forces();
    for (int a = 0; a < 7; ++a) tau(a) += amplitude * std::sin(0.013 * k * (a + 1) + a);
    plant.step(tau);
    reference.step(tau);
    hit_limit = hit_limit || reference.data->nefc > 0;
    for (int i = 0; i < reference.model->nv; ++i) {
      worst = std::max(worst, std::abs(plant.data()->qpos[i] - reference.data->qpos[i]));
      worst = std::max(worst, std::abs(plant.data()->qvel[i] - reference.data->qvel[i]) * 1e-3);
    }
    EXPECT_EQ(plant.time(), reference.data->time);
  }
  return worst;
}

TEST_F(Elastic, ItsStepIsMuJoCosEulerStepToRounding) {
  const std::vector<double> damping = {95.3, 95.3, 83.3, 83.3, 32.1, 32.1, 32.1};
  Plant alone(elastic_scene(kNominalStiffness, damping, kFrankaInertia));
  Plant with_arm(elastic_scene(kNominalStiffness, damping, kFrankaInertia), panda_friction(),
                 rigid_arm());
  bool limit = false;
  const double a = largest_difference(alone, 2.0, 2000, limit);
  EXPECT_FALSE(limit);
  const double b = largest_difference(with_arm, 2.0, 2000, limit);
  EXPECT_FALSE(limit);
  std::printf("2 s of torques: largest difference from mj_step %.3g (alone), %.3g (rigid arm)\n", a,
              b);
  // rounding, grown over 2000 steps; a wrong term (a damper, the armature)
  // moves the state by 1e-4 rad or more
  EXPECT_LT(a, 1e-10);
  EXPECT_LT(b, 1e-10);
  // the poses and the loop's model come from the rigid arm: the same as the model's own
  mj_forward(with_arm.model(), with_arm.data());
  const Eigen::Isometry3d tool = with_arm.tool_pose();
  const int site = mj_name2id(with_arm.model(), mjOBJ_SITE, kToolSite);
  EXPECT_TRUE(test::near_relative(
      tool.translation(), Eigen::Map<const Eigen::Vector3d>(with_arm.data()->site_xpos + 3 * site),
      0, 1e-12, "nozzle"));
}

TEST_F(Elastic, AtAJointLimitItIsMuJoCosOwnStep) {
  // torques that drive joint 4 into its upper limit: MuJoCo's constraint acts
  Plant with_arm(elastic_scene(kNominalStiffness, {50.0}, kFrankaInertia), panda_friction(),
                 rigid_arm());
  bool limit = false;
  const double d = largest_difference(with_arm, 30.0, 3000, limit);
  EXPECT_TRUE(limit);
  EXPECT_LT(d, 1e-9);
}

TEST_F(Elastic, ARigidArmThatIsNotTheModelsIsRefused) {
  SceneLayout moved;
  moved.rangefinder_offset = Eigen::Vector3d(0.01, 0, 0);
  EXPECT_NE(test::error_of([&] {
              Plant plant(elastic_scene(kNominalStiffness, {1.0}, kFrankaInertia), panda_friction(),
                          load_scene(scene_file(), "", moved));
            }).find("rigid arm"),
            std::string::npos);
}

}  // namespace
}  // namespace ppfc::app
