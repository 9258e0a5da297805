// The angles the controller reads (run/encoders.hpp) against what a noisy,
// quantised encoder must give, computed here: the spread of q is the noise,
// the spread of the 1 ms difference is sqrt(2) sigma / dt, and the order is
// offset, noise, then quantisation. In closed loop, one figure of
// docs/realism.md's table of robot sources.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run/encoders.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

using Eigen::VectorXd;

constexpr int kJoints = 7;
constexpr double kDt = 1e-3;  // the physics step: the robot's 1 kHz state

// a fixed, unremarkable pose
VectorXd angles() {
  VectorXd a(kJoints);
  a << 0.1, -0.7, 0.05, -2.3, 0.02, 1.6, 0.8;
  return a;
}

struct Spread {
  VectorXd mean, std;
};

// the mean and standard deviation, joint by joint, of n samples of f()
template <class F>
Spread spread_of(int n, F&& f) {
  VectorXd sum = VectorXd::Zero(kJoints), squares = VectorXd::Zero(kJoints);
  for (int i = 0; i < n; ++i) {
    const VectorXd x = f();
    sum += x;
    squares += x.cwiseProduct(x);
  }
  Spread s;
  s.mean = sum / n;
  s.std = (squares / n - s.mean.cwiseProduct(s.mean)).cwiseMax(0.0).cwiseSqrt();
  return s;
}

// 40000 samples a joint: the sample standard deviation of a normal variable
// errs by 1 / sqrt(2 n) = 0.35 % (one sigma); 2 % is more than five of them
constexpr int kSamples = 40000;
constexpr double kSpreadTolerance = 0.02;

// encoder.* as the model's settings, as run/run_config.cpp builds them
EncoderConfig config_of(const EncoderSection& e) { return {e.resolution_rad, e.noise_std_rad}; }

TEST(Encoders, TheSpreadOfTheAnglesIsTheNoise) {
  const double sigma = 3e-5;
  EncoderSection e;
  e.noise_std_rad = sigma;
  JointEncoders encoders(config_of(e), VectorXd::Zero(kJoints), kDt, 17);
  const VectorXd a = angles();
  encoders.reset(a);
  const Spread q = spread_of(kSamples, [&] {
    encoders.sample(a);
    return VectorXd(encoders.q() - a);
  });
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(q.std(j), sigma, kSpreadTolerance * sigma) << "joint " << j;
    EXPECT_NEAR(q.mean(j), 0.0, 5 * sigma / std::sqrt(kSamples)) << "joint " << j;
  }
  RecordProperty("q_std_over_sigma_joint1", std::to_string(q.std(0) / sigma));
}

TEST(Encoders, TheVelocitysSpreadIsRootTwoSigmaOverTheStep) {
  // dq = (q_k - q_k-1) / dt of two independent draws: variance 2 sigma^2 / dt^2
  const double sigma = 3e-5;
  EncoderSection e;
  e.noise_std_rad = sigma;
  JointEncoders encoders(config_of(e), VectorXd::Zero(kJoints), kDt, 23);
  const VectorXd a = angles();
  encoders.reset(a);
  const Spread qd = spread_of(kSamples, [&] {
    encoders.sample(a);
    return VectorXd(encoders.qd());
  });
  const double expected = std::sqrt(2.0) * sigma / kDt;
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(qd.std(j), expected, kSpreadTolerance * expected) << "joint " << j;
  }
  RecordProperty("qd_std_over_expected_joint1", std::to_string(qd.std(0) / expected));
  // a joint moving at a constant rate: the difference is the rate, plus that noise
  const VectorXd rate = VectorXd::LinSpaced(kJoints, -0.5, 0.5);
  JointEncoders moving(config_of(e), VectorXd::Zero(kJoints), kDt, 29);
  VectorXd at = a;
  moving.reset(at);
  const Spread m = spread_of(kSamples, [&] {
    at += rate * kDt;
    moving.sample(at);
    return VectorXd(moving.qd() - rate);
  });
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(m.mean(j), 0.0, 5 * expected / std::sqrt(kSamples)) << "joint " << j;
    EXPECT_NEAR(m.std(j), expected, kSpreadTolerance * expected) << "joint " << j;
  }
}

// r round(x / r), as a quantiser of resolution r gives it
double quantised(double x, double r) { return r * std::round(x / r); }

TEST(Encoders, OffsetThenNoiseThenQuantisation) {
  const double r = 1e-5;
  VectorXd offset(kJoints);
  offset << 3.3e-6, -7.1e-6, 2.5e-4, 0.0, -1.23e-5, 4.4e-7, 9.9e-6;  // no multiples of r
  // without noise: the offset comes off before the rounding, so that the
  // reading is a multiple of the resolution whatever the offset
  EncoderSection e;
  e.resolution_rad = r;
  JointEncoders exact(config_of(e), offset, kDt, 5);
  for (int k = 0; k < 200; ++k) {
    const VectorXd a = angles() + VectorXd::Constant(kJoints, 1.37e-6 * k);
    exact.sample(a);
    for (int j = 0; j < kJoints; ++j) {
      ASSERT_EQ(exact.q()(j), quantised(a(j) - offset(j), r)) << "joint " << j << ", step " << k;
    }
  }
  // with noise: every reading still a multiple of the resolution (the
  // rounding comes last), centred on the angle less the offset
  const double sigma = 4e-5;
  e.noise_std_rad = sigma;
  JointEncoders noisy(config_of(e), offset, kDt, 7);
  const VectorXd a = angles();
  double worst = 0;
  const Spread q = spread_of(kSamples, [&] {
    noisy.sample(a);
    for (int j = 0; j < kJoints; ++j) {
      worst = std::max(worst, std::abs(noisy.q()(j) / r - std::round(noisy.q()(j) / r)));
    }
    return VectorXd(noisy.q() - (a - offset));
  });
  EXPECT_LT(worst, 1e-6) << "a reading that is no multiple of the resolution";
  // the rounding of a noise wider than the step adds its r^2 / 12 (Sheppard)
  const double expected = std::sqrt(sigma * sigma + r * r / 12);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(q.mean(j), 0.0, 5 * expected / std::sqrt(kSamples)) << "joint " << j;
    EXPECT_NEAR(q.std(j), expected, kSpreadTolerance * expected) << "joint " << j;
  }
}

TEST(Encoders, ExactEncodersReadTheAnglesThemselves) {
  JointEncoders encoders(EncoderConfig{}, VectorXd::Zero(kJoints), kDt, 1);
  EXPECT_TRUE(encoders.exact());
  const VectorXd a = angles();
  encoders.reset(a);
  encoders.sample(a * 1.001);
  EXPECT_EQ(encoders.q(), a * 1.001);
  EXPECT_EQ(encoders.qd(), (a * 1.001 - a) / kDt);
}

TEST(Encoders, NoiseInClosedLoopAsDocsRealismGivesIt) {
  // docs/realism.md, "Each robot source alone": encoder noise 5e-6 rad,
  // PPFC+, nominal, no calibration error, seed 1: tracking rms 0.0098 mm,
  // bead placement rms 0.009 mm, true gap rms 0.0024 mm. The table's last
  // digit is its rounding: the run must land within half of it
  Scenario s = load_scenario(std::string(PPFC_SOURCE_DIR) + "/scenarios/nominal.yaml");
  apply_overlay(s, std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml");
  for (const char* set : {"calibration.translation_mm=[0,0,0]", "calibration.rotation_deg=[0,0,0]",
                          "encoder.noise_std_rad=5e-6"}) {
    apply_override_string(s, set);
  }
  validate_scenario(s, "test");
  RunOptions options;
  options.quiet = true;
  const RunMetrics m = run_world(build_world(s), options).metrics;
  RecordProperty("tracking_rms_mm", std::to_string(m.tracking_rms_mm));
  RecordProperty("bead_placement_rms_mm", std::to_string(m.bead_placement_rms_mm));
  RecordProperty("true_gap_rms_error_mm", std::to_string(m.true_gap_rms_error_mm));
  ASSERT_EQ(m.outcome, Outcome::completed);
  EXPECT_NEAR(m.tracking_rms_mm, 0.0098, 0.00005);
  EXPECT_NEAR(m.bead_placement_rms_mm, 0.009, 0.0005);
  EXPECT_NEAR(m.true_gap_rms_error_mm, 0.0024, 0.00005);
}

}  // namespace
}  // namespace ppfc::app
