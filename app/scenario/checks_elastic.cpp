// The checks of series-elastic joints (sim/elastic_joints.hpp): they compile
// the scene and sample its poses (the other checks between keys: checks.cpp).

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "scenario/blame.hpp"
#include "sim/elastic_modes.hpp"
#include "sim/scene.hpp"

namespace ppfc::app::detail {

namespace {

constexpr int kElasticPoses = 256;  // poses elastic_modes samples (a few ms)

// the largest physics step (ms) at most max_ms that divides the control period
double time_step_dividing(double control_ms, double max_ms) {
  return control_ms / std::ceil(control_ms / max_ms * (1 - 1e-12));
}

// a list of one number for every joint of the scene, or one per joint
void check_per_joint(const Blame& blame, const std::string& key, const std::vector<double>& values,
                     int joints) {
  if (values.size() <= 1 || static_cast<int>(values.size()) == joints) return;
  blame.fail(key, "one number for every joint or " + std::to_string(joints) +
                      " (one per joint of robot.mjcf)");
}

// the springs' fastest mode within what the physics step integrates (sim/elastic_modes.hpp)
void check_spring_rate(const Blame& blame, const Scenario& s, const ElasticModes& modes) {
  const double dt = s.sim.timestep_ms * 1e-3;
  if (modes.spring_rate <= max_spring_rate(dt)) return;
  const double scale = std::pow(max_spring_rate(dt) / modes.spring_rate, 2);
  const double max_ms = max_spring_rate(1.0) / modes.spring_rate * 1e3;
  const std::vector<double>& k = s.elasticity.stiffness_nm_rad;
  const int joint = modes.spring_axis + 1;
  const double joint_k = k.size() == 1 ? k[0] : k[modes.spring_axis];
  const std::string step = "sim.timestep_ms at most " + num(max_ms) + " (" +
                           num(time_step_dividing(s.controller.dt_ms, max_ms)) +
                           " divides controller.dt_ms)";
  const std::string why = "the springs' fastest mode over the arm's poses, " +
                          num(modes.spring_rate) + " rad/s (mostly joint " + std::to_string(joint) +
                          "'s spring), must stay below " + num(kSpringMargin * 2) +
                          " / sim.timestep_ms";
  if (blame.pick({"elasticity.stiffness_nm_rad", "sim.timestep_ms"}) == "sim.timestep_ms") {
    blame.fail("sim.timestep_ms", step.substr(std::string("sim.timestep_ms ").size()) +
                                      ", for the physics step to integrate "
                                      "elasticity.stiffness_nm_rad stably: " +
                                      why);
  }
  blame.fail("elasticity.stiffness_nm_rad",
             "springs the physics step integrates stably: " + why + " (" +
                 num(max_spring_rate(dt)) + " rad/s at sim.timestep_ms " + num(s.sim.timestep_ms) +
                 "); stiffnesses at most " + num(scale) + " times these (joint " +
                 std::to_string(joint) + " at most " + num(scale * joint_k) + " Nm/rad), or " +
                 step);
}

// the joint loop on the elastic joints' motors: its mass matrix is up to
// motor_gain times the inertia its torques drive (sim/elastic_modes.hpp)
void check_motor_loop(const Blame& blame, const Scenario& s, const ElasticModes& modes) {
  const double dt = s.sim.timestep_ms * 1e-3;
  const double max_hz =
      max_motor_loop_bandwidth_hz(s.sim.joint_damping_ratio, dt, modes.motor_gain);
  if (s.sim.joint_bandwidth_hz <= max_hz) return;
  blame.fail(blame.pick({"sim.joint_bandwidth_hz", "elasticity.motor_inertia_kgm2",
                         "elasticity.stiffness_nm_rad", "sim.timestep_ms"}),
             "a joint loop the physics step runs stably on the motors of elastic joints: the "
             "loop's mass matrix (link and motor) is up to " +
                 num(modes.motor_gain) +
                 " times the inertia a motor drives alone (elasticity.motor_inertia_kgm2; [] is "
                 "the scene's armature), so sim.joint_bandwidth_hz at most " +
                 num(max_hz) + " Hz at sim.timestep_ms " + num(s.sim.timestep_ms) +
                 "; heavier motors or a shorter step allow more");
}

// what f computes from the compiled scene, MuJoCo's and the plant's
// refusals of it a ScenarioError on robot.mjcf
template <class F>
auto on_the_scene(const Blame& blame, const Scenario& s, F&& f) {
  try {
    return f();
  } catch (const ScenarioError&) {
    throw;
  } catch (const Error& e) {
    blame.fail_found("robot.mjcf", "a scene the elasticity.* keys can be built in",
                     quote(s.robot.mjcf) + " (" + e.what() + ")");
  }
}

// What the checks read from the compiled scene, compiled once per process
// for each MJCF and elasticity (a composed scenario is checked after each of
// its layers, a study checks every trial, with the same scene): its motors,
// and the modes of its elastic joints
template <class Key, class Value, class F>
Value remembered(const Key& key, F&& compute) {
  static std::mutex mutex;
  static std::map<Key, Value> values;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = values.find(key); it != values.end()) return it->second;
  return values.emplace(key, compute()).first->second;
}

int scene_motors(const std::string& mjcf) {
  return remembered<std::string, int>(mjcf, [&] { return load_model(mjcf)->nu; });
}

ElasticModes scene_modes(const std::string& mjcf, const JointElasticity& joints) {
  using Key =
      std::tuple<std::string, std::vector<double>, std::vector<double>, std::vector<double>>;
  return remembered<Key, ElasticModes>(
      Key{mjcf, joints.stiffness, joints.damping, joints.motor_inertia}, [&] {
        SceneLayout layout;
        layout.elasticity = joints;
        return elastic_modes(*load_scene(mjcf, "", layout), kElasticPoses);
      });
}

}  // namespace

// series-elastic joints (sim/elastic_joints.hpp): on the dynamic plant only,
// lists that fit the scene's joints, springs and a joint loop the physics
// step integrates stably (the scene compiled, its poses sampled: a few ms)
void check_elasticity(const Blame& blame, const Scenario& s) {
  const ElasticitySection& e = s.elasticity;
  const bool springs = std::any_of(e.stiffness_nm_rad.begin(), e.stiffness_nm_rad.end(),
                                   [](double k) { return k > 0; });
  if (springs && s.sim.plant == PlantKind::kinematic) {
    if (blame.pick({"elasticity.stiffness_nm_rad", "sim.plant"}) == "sim.plant") {
      blame.fail("sim.plant", "mujoco with elasticity.stiffness_nm_rad " +
                                  find_key("elasticity.stiffness_nm_rad")->write(s) +
                                  " (a kinematic robot's joints are rigid)");
    }
    blame.fail("elasticity.stiffness_nm_rad",
               "0 (rigid joints) with sim.plant kinematic (a kinematic robot's joints are rigid)");
  }
  const JointElasticity joints{e.stiffness_nm_rad, e.damping_nms_rad, e.motor_inertia_kgm2};
  if (joints.rigid() || s.sim.plant == PlantKind::kinematic) return;
  const int n = on_the_scene(blame, s, [&] { return scene_motors(s.robot.mjcf); });
  check_per_joint(blame, "elasticity.stiffness_nm_rad", e.stiffness_nm_rad, n);
  check_per_joint(blame, "elasticity.damping_nms_rad", e.damping_nms_rad, n);
  check_per_joint(blame, "elasticity.motor_inertia_kgm2", e.motor_inertia_kgm2, n);
  if (!springs) return;  // rigid motors in series: check_time_steps' loop
  const ElasticModes modes =
      on_the_scene(blame, s, [&] { return scene_modes(s.robot.mjcf, joints); });
  check_spring_rate(blame, s, modes);
  check_motor_loop(blame, s, modes);
}

}  // namespace ppfc::app::detail
