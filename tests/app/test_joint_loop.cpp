// The robot's joint velocity interface on the MuJoCo plant: velocity
// tracking of the joint loop, its stability bound and control law, and the
// command stream's ramp, latency and limiter.

#include "plant_test_support.hpp"

namespace ppfc::app {
namespace {

// ---- the joint velocity interface ----

// 0.1 rad/s sinusoids on every joint, sent every 10 ms as the PPFC sends them;
// the velocity at the end of each period against the command, rad/s
struct Tracking {
  double rms = 0, max = 0, max_tau_ratio = 0;
  long torque_clips = 0;
  bool healthy = false;
};

Tracking track_sinusoids(Plant& plant, JointController& controller) {
  const VectorXd q0 = test::panda_ready_pose();
  plant.reset(q0);
  controller.reset(q0, plant.bias_forces());
  const double amplitude = 0.1, duration = 4.0, settle = 0.2;
  VectorXd qd_cmd(7);
  double sum_sq = 0;
  long samples = 0;
  Tracking out;
  const int steps = static_cast<int>(duration / plant.timestep());
  for (int k = 0; k < steps; ++k) {
    if (k % 10 == 0) {
      const double t = plant.time();
      for (int j = 0; j < 7; ++j) qd_cmd(j) = amplitude * std::sin(2 * M_PI * (0.3 + 0.1 * j) * t);
      controller.set_velocity_command(qd_cmd);
    }
    step_robot(plant, controller);
    out.max_tau_ratio = std::max(
        out.max_tau_ratio,
        (controller.torque().cwiseAbs().array() / plant.torque_limits().array()).maxCoeff());
    if (plant.time() >= settle && (k + 1) % 10 == 0) {
      const VectorXd e = plant.qd() - qd_cmd;
      sum_sq += e.squaredNorm();
      out.max = std::max(out.max, e.cwiseAbs().maxCoeff());
      samples += 7;
    }
  }
  out.rms = std::sqrt(sum_sq / samples);
  out.torque_clips = controller.clip_counts().torque;
  out.healthy = plant.healthy();
  return out;
}

TEST_F(PlantTest, TracksSinusoidalVelocityCommandsFromFiveToAHundredHertz) {
  Plant plant = plant_without_skin();
  for (double hz : {5.0, 10.0, 30.0, 100.0}) {
    JointController controller = make_controller(plant, hz);
    const Tracking t = track_sinusoids(plant, controller);
    std::printf(
        "joint loop at %5.1f Hz: velocity error RMS %.3g rad/s, max %.3g, max |tau|/limit "
        "%.3f\n",
        hz, t.rms, t.max, t.max_tau_ratio);
    // measured: 1.06e-3 (5 Hz), 3.7e-4 (10 Hz), 1.4e-4 (100 Hz) rad/s RMS,
    // with a fifth of the friction left uncompensated
    EXPECT_LT(t.rms, 2.0e-3) << hz << " Hz";
    EXPECT_LT(t.max, 5.0e-3) << hz << " Hz";
    EXPECT_LE(t.max_tau_ratio, 1.0);
    EXPECT_EQ(t.torque_clips, 0);
    EXPECT_TRUE(t.healthy);
  }
}

TEST_F(PlantTest, AFastLoopStaysStableOnAVelocityStep) {
  // a loop that limits its torque rate to 1000 Nm/s lets a 0.05 rad/s step of
  // the shoulder at 50 Hz oscillate to 10 rad/s within 0.5 s; this one has no
  // such limit (sim/joint_controller.hpp)
  Plant plant = plant_without_skin();
  for (double hz : {50.0, 100.0}) {
    JointController controller = make_controller(plant, hz);
    plant.reset(test::panda_ready_pose());
    controller.reset(plant.q(), plant.bias_forces());
    VectorXd cmd = VectorXd::Zero(7);
    cmd(1) = 0.05;
    controller.set_velocity_command(cmd);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
      step_robot(plant, controller);
      worst = std::max(worst, plant.qd().cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 0.06) << hz << " Hz";
    EXPECT_NEAR(plant.qd()(1), 0.05, 1e-4) << hz << " Hz";
    EXPECT_TRUE(plant.healthy());
  }
}

TEST(JointLoop, TheBandwidthBoundIsTheDiscreteStabilityLimit) {
  // e_{k+1} from the torque held over a step and semi-implicit integration;
  // at the bound divided by the margin the loop is marginal, below it it decays
  const double dt = 1e-3;
  for (double zeta : {0.5, 1.0, 2.0}) {
    const double limit_hz = max_joint_bandwidth_hz(zeta, dt) / kJointLoopMargin;
    const auto grows = [&](double hz) {
      const double w = 2 * M_PI * hz;
      double e = 1e-3, v = 0;
      for (int k = 0; k < 20000; ++k) {
        v += dt * (-2 * zeta * w * v - w * w * e);
        e += dt * v;
      }
      return !(std::abs(e) <= 1e-3);  // a diverged loop ends in inf or NaN
    };
    EXPECT_FALSE(grows(0.98 * limit_hz)) << "zeta " << zeta;
    EXPECT_TRUE(grows(1.02 * limit_hz)) << "zeta " << zeta;
  }
  EXPECT_NEAR(max_joint_bandwidth_hz(1.0, 1e-3), 105.5, 0.1);
}

TEST(JointLoop, TheControlLawAndTheTorqueLimit) {
  JointControllerConfig c;
  c.bandwidth = 2 * M_PI * 10;
  c.damping_ratio = 1.0;
  c.torque_limit = (VectorXd(2) << 87, 12).finished();
  c.stream.dt = 1e-3;
  c.stream.command_period = 1e-2;
  c.friction.a = (VectorXd(2) << 0.5, 0.3).finished();
  c.friction.alpha = (VectorXd(2) << 5.0, 17.0).finished();
  c.friction.phi = (VectorXd(2) << 0.04, -0.02).finished();
  c.viscous = VectorXd::Constant(2, 1.0);
  c.friction_compensation = 0.8;
  JointController controller(c);
  const VectorXd zero = VectorXd::Zero(2);
  const Eigen::MatrixXd mass = Eigen::Vector2d(2.0, 0.5).asDiagonal();

  // far from the reference: the torque limits
  controller.reset(zero, zero);
  const VectorXd far = VectorXd::Constant(2, -1.0);
  const VectorXd tau_far = controller.update(far, zero, zero, mass);
  EXPECT_DOUBLE_EQ(tau_far(0), 87.0);
  EXPECT_DOUBLE_EQ(tau_far(1), 12.0);
  EXPECT_EQ(controller.clip_counts().torque, 2);

  // inside them: tau = M (qdd_d + 2 zeta w (qd_d - qd) + w^2 (q_d - q)) + bias + f_c tau_fric(qd)
  controller.reset(zero, zero);
  const VectorXd q(Eigen::Vector2d(1e-4, -2e-4)), qd(Eigen::Vector2d(1e-3, 0)),
      bias(Eigen::Vector2d(0.1, 0.2));
  const double w = c.bandwidth;
  VectorXd fric(2);
  friction_torque(c.friction, qd, fric);
  fric += qd;  // the viscous part
  const VectorXd tau = controller.update(q, qd, bias, mass);
  EXPECT_NEAR(tau(0), 2.0 * (-2 * w * 1e-3 - w * w * 1e-4) + 0.1 + 0.8 * fric(0), 1e-12);
  EXPECT_NEAR(tau(1), 0.5 * (w * w * 2e-4) + 0.2 + 0.8 * fric(1), 1e-12);

  // a command ramps in over one command period, and q_d integrates the ramp exactly
  controller.reset(zero, zero);
  controller.set_velocity_command(VectorXd::Constant(2, 0.5));
  for (int k = 0; k < 5; ++k) controller.update(zero, zero, zero, mass);
  EXPECT_NEAR(controller.qd_ref()(0), 0.25, 1e-15);
  for (int k = 0; k < 5; ++k) controller.update(zero, zero, zero, mass);
  EXPECT_NEAR(controller.qd_ref()(0), 0.5, 1e-15);
  EXPECT_NEAR(controller.q_ref()(0), 0.5 * 50.0 * 0.01 * 0.01, 1e-15);  // a t^2 / 2
  for (int k = 0; k < 10; ++k) controller.update(zero, zero, zero, mass);
  EXPECT_NEAR(controller.q_ref()(0), 0.0025 + 0.005, 1e-15);
}

CommandStreamConfig panda_stream(double latency = 0.0) {
  CommandStreamConfig c;
  c.dt = 1e-3;
  c.command_period = 1e-2;
  c.latency = latency;
  c.velocity_limit = Eigen::Map<const VectorXd>(kQdMax.data(), 7);
  c.acceleration_limit = Eigen::Map<const VectorXd>(kQddMax.data(), 7);
  c.jerk_limit = Eigen::Map<const VectorXd>(kJerkMax.data(), 7);
  return c;
}

TEST(CommandStream, RampsEachCommandInLinearlyAndDelaysItByTheLatency) {
  for (double latency_ms : {0.0, 3.0, 2.5}) {
    CommandStream stream(7, panda_stream(latency_ms * 1e-3));
    std::vector<VectorXd> sent, received;
    for (int period = 0; period < 4; ++period) {
      stream.set_command(VectorXd::Constant(7, 0.01 * (period + 1)));
      for (int k = 0; k < 10; ++k) {
        received.push_back(stream.next());
        sent.push_back(stream.sent());
      }
    }
    for (int i = 0; i < 40; ++i) {
      // the ramp: 1/10 of the step per sample
      const double expected = 0.01 * (i / 10) + 0.001 * (i % 10 + 1);
      ASSERT_NEAR(sent[i](3), expected, 1e-15) << "sample " << i;
      const double back = i - latency_ms;  // samples
      // before the first sample the line holds zeros
      const auto sent_at = [&](double k) { return k < 0 ? 0.0 : sent[static_cast<int>(k)](3); };
      const double f = back - std::floor(back);
      const double at = (1 - f) * sent_at(std::floor(back)) + f * sent_at(std::ceil(back));
      ASSERT_NEAR(received[i](3), at, 1e-15) << "sample " << i << ", latency " << latency_ms;
    }
    EXPECT_EQ(stream.limited_samples(), 0);
  }
}

TEST(CommandStream, TheLimiterKeepsJerkAccelerationAndVelocityWithinThePandasLimits) {
  CommandStream stream(7, panda_stream());
  const VectorXd jerk_max = Eigen::Map<const VectorXd>(kJerkMax.data(), 7);
  const VectorXd accel_max = Eigen::Map<const VectorXd>(kQddMax.data(), 7);
  const VectorXd qd_max = Eigen::Map<const VectorXd>(kQdMax.data(), 7);
  // jumps no robot accepts: to 5 rad/s (beyond every limit), then back to -1
  VectorXd v = VectorXd::Zero(7), a = VectorXd::Zero(7);
  for (int k = 0; k < 3000; ++k) {
    if (k % 1000 == 0) stream.set_command(VectorXd::Constant(7, k < 1000 ? 5.0 : -1.0));
    stream.next();
    const VectorXd a_new = (stream.sent() - v) / 1e-3;
    for (int j = 0; j < 7; ++j) {
      ASSERT_LE(std::abs(a_new(j) - a(j)) / 1e-3, jerk_max(j) * (1 + 1e-9)) << "step " << k;
      ASSERT_LE(std::abs(a_new(j)), accel_max(j) * (1 + 1e-9)) << "step " << k;
      ASSERT_LE(std::abs(stream.sent()(j)), qd_max(j) * (1 + 1e-9)) << "step " << k;
    }
    v = stream.sent();
    a = a_new;
  }
  // it settles on the last command, and it said that it limited
  EXPECT_LT((stream.sent() - VectorXd::Constant(7, -1.0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(stream.limited_samples(), 0);
}

}  // namespace
}  // namespace ppfc::app
