// Series-elastic joints in closed loop: a stiff joint against the rigid one,
// read on either side, and the scenario's refusals of what the plant cannot
// run.

#include "elastic_test_support.hpp"
#include "scenario/overlay.hpp"

namespace ppfc::app {
namespace {

// ---- in closed loop, and the scenario's keys ----

// short.yaml with overrides, as --set applies them (checked, the last one blamed first)
RunMetrics short_run(const std::vector<std::string>& overrides) {
  return run_world(build_world(load_scenario(kShort, overrides)), {"", true, false, {}}).metrics;
}

TEST_F(Elastic, AStiffJointIsTheRigidJoint) {
  // 1e7 Nm/rad on every joint needs a step of 0.03 ms (the check's); 0.025
  // divides 10 ms. The controller reads the link side, where the rigid
  // plant's angles are: the plant itself must be the rigid one
  const RunMetrics rigid = short_run({"sim.timestep_ms=0.025"});
  const RunMetrics stiff = short_run(
      {"sim.timestep_ms=0.025", "elasticity.stiffness_nm_rad=1e7", "elasticity.measured=link"});
  std::printf(
      "tracking rms: rigid %.6f mm, 1e7 Nm/rad %.6f mm (%.3g); layer height rms %.7f / %.7f mm "
      "(%.3g)\n",
      rigid.tracking_rms_mm, stiff.tracking_rms_mm, stiff.tracking_rms_mm - rigid.tracking_rms_mm,
      rigid.layer_height_rms_error_mm, stiff.layer_height_rms_error_mm,
      stiff.layer_height_rms_error_mm - rigid.layer_height_rms_error_mm);
  EXPECT_EQ(rigid.outcome, Outcome::completed);
  EXPECT_EQ(stiff.outcome, Outcome::completed);
  // measured 2026-12-25 (main 481f2a3, the rangefinder's clock fixed):
  // tracking 0.242810 and 0.242845 mm, layer height 0.0050388 and 0.0050281
  // mm; each bound 1.5 times the difference
  EXPECT_NEAR(stiff.tracking_rms_mm, rigid.tracking_rms_mm, 5.2e-5);
  EXPECT_NEAR(stiff.layer_height_rms_error_mm, rigid.layer_height_rms_error_mm, 1.6e-5);
  EXPECT_EQ(stiff.torque_clipping_steps, 0);
}

TEST_F(Elastic, ReadOnTheMotorSideAStiffJointHidesOnlyItsSag) {
  // reading the motor side, the controller does not see the link's sag under
  // gravity, g / k: about 3 urad at 1e7 Nm/rad, a few um at the nozzle. The
  // bead the skin gets matches the rigid plant's to that
  const RunMetrics rigid = short_run({"sim.timestep_ms=0.025"});
  const RunMetrics stiff = short_run({"sim.timestep_ms=0.025", "elasticity.stiffness_nm_rad=1e7"});
  EXPECT_EQ(stiff.outcome, Outcome::completed);
  std::printf(
      "bead placement rms: rigid %.6f mm, 1e7 Nm/rad (motor side read) %.6f mm (%.3g); true gap "
      "rms %.7f / %.7f mm (%.3g)\n",
      rigid.bead_placement_rms_mm, stiff.bead_placement_rms_mm,
      stiff.bead_placement_rms_mm - rigid.bead_placement_rms_mm, rigid.true_gap_rms_error_mm,
      stiff.true_gap_rms_error_mm, stiff.true_gap_rms_error_mm - rigid.true_gap_rms_error_mm);
  // measured 2026-12-25 (main 481f2a3): 0.429128 and 0.429145 mm (2e-5 mm,
  // far under the sag's estimate: the registration and the layer loop take
  // most of it out), true gap 0.0050388 and 0.0050282 mm; each bound 1.5
  // times the difference
  EXPECT_NEAR(stiff.bead_placement_rms_mm, rigid.bead_placement_rms_mm, 2.5e-5);
  EXPECT_NEAR(stiff.true_gap_rms_error_mm, rigid.true_gap_rms_error_mm, 1.58e-5);
}

// a YAML list of the numbers
std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t j = 0; j < v.size(); ++j) out += (j ? "," : "") + std::to_string(v[j]);
  return out + "]";
}

TEST_F(Elastic, ReadOnTheLinkSidePPFCPlusLosesThePathUndampedAndPrintsAtTheLabsDamping) {
  // docs/realism.md, "Each robot source alone": the lab's springs and
  // Franka's motor inertias, the controller reading the link side, each
  // motor-side mode damped to zeta (D = 2 zeta sqrt(k J_m), computed here):
  // the 100 Hz loop closed around the spring rings at zeta 0.05 and loses
  // the path; at the lab's 0.5 it prints
  const auto outcome = [](double zeta) {
    std::vector<double> damping;
    for (std::size_t j = 0; j < kNominalStiffness.size(); ++j) {
      damping.push_back(2 * zeta * std::sqrt(kNominalStiffness[j] * kFrankaInertia[j]));
    }
    Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml");
    apply_overlay(s, std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml");
    for (const std::string& set :
         {std::string("calibration.translation_mm=[0,0,0]"),
          std::string("calibration.rotation_deg=[0,0,0]"),
          "elasticity.stiffness_nm_rad=" + list(kNominalStiffness),
          "elasticity.motor_inertia_kgm2=" + list(kFrankaInertia),
          "elasticity.damping_nms_rad=" + list(damping), std::string("elasticity.measured=link")}) {
      apply_override_string(s, set);
    }
    validate_scenario(s, "test");
    return run_world(build_world(s), {"", true, false, {}}).metrics;
  };
  const RunMetrics ringing = outcome(0.05), damped = outcome(0.5);
  std::printf("zeta 0.05: %s, tracking %.4f mm; zeta 0.5: %s, tracking %.4f mm\n",
              outcome_text(ringing.outcome), ringing.tracking_rms_mm, outcome_text(damped.outcome),
              damped.tracking_rms_mm);
  // the undamped ringing drives the nozzle into the skin before it leaves the
  // path: the gap rule (sim.max_gap_error_s) ends the run first
  EXPECT_EQ(ringing.outcome, Outcome::nozzle_in_skin);
  EXPECT_EQ(damped.outcome, Outcome::completed);
  // docs/realism.md: 0.0060 mm at zeta 0.5, seed 1
  EXPECT_NEAR(damped.tracking_rms_mm, 0.0060, 0.00005);
}

// the message of the error loading short.yaml with these overrides throws
std::string refusal(const std::vector<std::string>& overrides) {
  return test::error_of([&] { load_scenario(kShort, overrides); });
}

void expect_mentions(const std::string& message, const std::vector<std::string>& parts) {
  ASSERT_FALSE(message.empty());
  for (const std::string& p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
}

TEST_F(Elastic, TheScenarioRefusesWhatThePlantCannotRun) {
  const std::string franka =
      "elasticity.motor_inertia_kgm2=[0.6057,0.6057,0.4625,0.4625,0.2055,0.2055,0.2055]";
  // lists that fit no joints
  expect_mentions(refusal({"elasticity.stiffness_nm_rad=[1e3,1e3,1e3]"}),
                  {"key 'elasticity.stiffness_nm_rad'", "7 (one per joint of robot.mjcf)",
                   "found [1000, 1000, 1000]"});
  expect_mentions(refusal({"elasticity.stiffness_nm_rad=1e3", "elasticity.damping_nms_rad=[1,2]"}),
                  {"key 'elasticity.damping_nms_rad'", "found [1, 2]"});
  // too stiff for the step: the largest stiffness and the step it needs
  expect_mentions(refusal({franka, "elasticity.stiffness_nm_rad=1e5"}),
                  {"key 'elasticity.stiffness_nm_rad'", "sim.timestep_ms at most 0.3",
                   "joint 7 at most 9", "found [1e+05]"});
  // the same set by the step last blames the step
  expect_mentions(
      refusal({franka, "elasticity.stiffness_nm_rad=1e5", "sim.timestep_ms=0.5"}),
      {"key 'sim.timestep_ms'", "at most 0.3", "elasticity.stiffness_nm_rad", "found 0.5"});
  EXPECT_EQ(refusal({franka, "elasticity.stiffness_nm_rad=1e5", "sim.timestep_ms=0.25"}), "");
  // the scene's light motors: the joint loop on them would ring at 10 Hz
  expect_mentions(refusal({"elasticity.stiffness_nm_rad=5e3"}),
                  {"key 'elasticity.stiffness_nm_rad'", "sim.joint_bandwidth_hz at most 3",
                   "elasticity.motor_inertia_kgm2"});
  EXPECT_EQ(refusal({"elasticity.stiffness_nm_rad=5e3", "sim.joint_bandwidth_hz=2.5"}), "");
  // springs on a kinematic robot
  expect_mentions(refusal({franka, "elasticity.stiffness_nm_rad=5e3", "sim.plant=kinematic"}),
                  {"key 'sim.plant'", "elasticity.stiffness_nm_rad", "found kinematic"});
  expect_mentions(refusal({"sim.plant=kinematic", "elasticity.stiffness_nm_rad=5e3"}),
                  {"key 'elasticity.stiffness_nm_rad'", "sim.plant kinematic", "found [5000]"});
  // a file MuJoCo cannot compile is the scenario's error, on robot.mjcf
  const std::vector<std::string> not_a_scene = {
      "robot.mjcf=" + std::string(PPFC_SOURCE_DIR) + "/README.md", franka,
      "elasticity.stiffness_nm_rad=5e3"};
  EXPECT_THROW(load_scenario(kShort, not_a_scene), ScenarioError);
  expect_mentions(refusal(not_a_scene), {"key 'robot.mjcf'", "README.md"});
  // the nominal springs on Franka's motors pass
  EXPECT_EQ(refusal({franka, "elasticity.stiffness_nm_rad=[1.5e4,1.5e4,1.5e4,1.5e4,5e3,5e3,5e3]"}),
            "");
}

}  // namespace
}  // namespace ppfc::app
