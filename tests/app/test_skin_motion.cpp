// The patient's motion (surface/skin_motion.hpp): each part against its own
// definition, the tremor's rms and band against an independent spectrum.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "surface/skin.hpp"
#include "surface/skin_motion.hpp"

namespace ppfc::app {
namespace {

// the displacement along one skin axis, sampled at rate over duration
std::vector<double> samples(const SkinMotion& motion, int axis, double duration, double rate) {
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(duration * rate); ++i) {
    out.push_back(motion.displacement_in_skin_frame(i / rate)(axis));
  }
  return out;
}

double rms(const std::vector<double>& x) {
  double sum = 0;
  for (double v : x) sum += v * v;
  return std::sqrt(sum / x.size());
}

// the power of x at frequency f (Hz), a plain DFT at rate
double power_at(const std::vector<double>& x, double f, double rate) {
  std::complex<double> sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sum += x[i] * std::polar(1.0, -2.0 * M_PI * f * i / rate);
  }
  return std::norm(sum);
}

TEST(SkinMotion, AtRestByDefault) {
  const SkinMotion still(PatientMotionParams{}, Eigen::Matrix3d::Identity(), 1);
  EXPECT_FALSE(still.moving());
  for (double t : {0.0, 1.0, 100.0}) EXPECT_EQ(still.displacement(t), Eigen::Vector3d::Zero());
}

TEST(SkinMotion, DriftAndBreathingInTheSkinFrame) {
  PatientMotionParams p;
  p.drift_mm_per_min = {0.0, 0.6, 0.0};
  p.breathing_amplitude_mm = {0.0, 0.0, 0.5};
  p.breathing_period_s = 4.0;
  // the skin frame turned 90 deg about z: its y axis is the base frame's -x
  const Eigen::Matrix3d turn = rotation_zyx_deg({0.0, 0.0, 90.0});
  const SkinMotion motion(p, turn, 1);
  ASSERT_TRUE(motion.moving());
  // a quarter period in, the breathing is at its amplitude; 60 s in, 0.6 mm of drift
  const Eigen::Vector3d quarter = motion.displacement_in_skin_frame(1.0);
  EXPECT_NEAR(quarter.z(), 0.5e-3, 1e-15);
  EXPECT_NEAR(quarter.y(), 0.6e-3 / 60.0, 1e-15);
  const Eigen::Vector3d minute = motion.displacement(60.0);
  EXPECT_NEAR(minute.x(), -0.6e-3, 1e-12);
  EXPECT_NEAR(minute.y(), 0.0, 1e-12);
  EXPECT_NEAR(minute.z(), 0.5e-3 * std::sin(2 * M_PI * 60.0 / 4.0), 1e-12);
}

TEST(SkinMotion, TremorHasItsRmsAndItsBand) {
  PatientMotionParams p;
  p.tremor_rms_mm = {0.03, 0.0, 0.01};
  p.tremor_band_hz = {6.0, 12.0};
  const SkinMotion motion(p, Eigen::Matrix3d::Identity(), 7);
  const double rate = 200.0;
  const std::vector<double> x = samples(motion, 0, 60.0, rate);
  const std::vector<double> z = samples(motion, 2, 60.0, rate);
  EXPECT_NEAR(rms(x), 0.03e-3, 0.1 * 0.03e-3);
  EXPECT_NEAR(rms(z), 0.01e-3, 0.1 * 0.01e-3);
  EXPECT_EQ(rms(samples(motion, 1, 10.0, rate)), 0.0);
  // the spectrum over 0.5-40 Hz in 0.1 Hz bins: its power lies in the band
  const std::vector<double> window(x.begin(), x.begin() + static_cast<int>(20 * rate));
  double inside = 0, total = 0;
  for (double f = 0.5; f <= 40.0; f += 0.1) {
    const double power = power_at(window, f, rate);
    total += power;
    if (f >= 5.5 && f <= 12.5) inside += power;
  }
  EXPECT_GT(inside / total, 0.95) << "power inside 5.5-12.5 Hz";
}

TEST(SkinMotion, SeededAndEachAxisItsOwn) {
  PatientMotionParams p;
  p.tremor_rms_mm = {0.0, 0.02, 0.0};
  const SkinMotion a(p, Eigen::Matrix3d::Identity(), 3);
  const SkinMotion b(p, Eigen::Matrix3d::Identity(), 3);
  const SkinMotion c(p, Eigen::Matrix3d::Identity(), 4);
  p.tremor_rms_mm = {0.05, 0.02, 0.0};
  const SkinMotion with_x(p, Eigen::Matrix3d::Identity(), 3);
  for (double t : {0.1, 1.7, 33.3}) {
    EXPECT_EQ(a.displacement(t), b.displacement(t));
    EXPECT_NE(a.displacement(t).y(), c.displacement(t).y());
    // switching the x axis's tremor on leaves the y axis's as it was
    EXPECT_EQ(a.displacement(t).y(), with_x.displacement(t).y());
  }
}

}  // namespace
}  // namespace ppfc::app
