// The approach settles on what the encoders' noise allows: its test of the
// tool on the line over the first point asks for 20 um and 0.1 deg, or for
// four standard deviations of the error the noise alone puts into the angles
// it reads when that is more. Closed loop on a short raster up to 5e-5 rad.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "metrics/outcome.hpp"
#include "run/approach_phase.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";
const std::string kPlus = std::string(PPFC_SOURCE_DIR) + "/scenarios/tuned/plus.yaml";

// the short raster, smaller, with PPFC+ or the paper's controller, encoders of this noise
RunResult run_noisy(double noise_rad, bool plus) {
  Scenario s = load_scenario(kShort, {"path.area_mm2=20", "sim.time_limit_s=30",
                                      "encoder.noise_std_rad=" + std::to_string(noise_rad)});
  if (plus) apply_overlay(s, kPlus);
  return run_world(build_world(s), {"", true, true, {}});
}

// seconds from the start to the first printing row
double approach_time(const RunResult& r) {
  for (const TraceRow& row : r.trace) {
    if (row.status.kind != StepKind::approach) return row.t;
  }
  return INFINITY;
}

// the tool's offset across n and its axis' angle from the tool axis at q,
// when each joint reads its angle off by the Gaussian noise of std sigma:
// rms over draws, computed through the forward kinematics (no Jacobian)
struct NoiseError {
  double lateral_rms = 0, axis_rms = 0, lateral_beyond = 0, axis_beyond = 0;
};
NoiseError monte_carlo(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::Vector3d& n,
                       double sigma, const SettleTolerances& tolerances) {
  Kinematics at(model.dof()), read(model.dof());
  forward_kinematics(model, q, at);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  NoiseError e;
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) {
    Eigen::VectorXd noisy = q;
    for (Eigen::Index j = 0; j < q.size(); ++j) noisy(j) += noise(rng);
    forward_kinematics(model, noisy, read);
    const Eigen::Vector3d d = read.p - at.p;
    const double lateral = (d - d.dot(n) * n).norm();
    const double axis = std::atan2(read.n.cross(at.n).norm(), read.n.dot(at.n));
    e.lateral_rms += lateral * lateral / draws;
    e.axis_rms += axis * axis / draws;
    e.lateral_beyond += (lateral > tolerances.lateral) / static_cast<double>(draws);
    e.axis_beyond += (axis > tolerances.axis) / static_cast<double>(draws);
  }
  e.lateral_rms = std::sqrt(e.lateral_rms);
  e.axis_rms = std::sqrt(e.axis_rms);
  return e;
}

TEST(ApproachSettle, TheTolerancesAreFourStandardDeviationsOfTheEncodersError) {
  const World w = build_world(load_scenario(kShort));
  const Eigen::Vector3d n = w.path.normal(0);
  // exact encoders: the fixed 20 um and 0.1 deg, exactly
  const SettleTolerances exact = settle_tolerances(w.model, w.q_start, n, EncoderConfig{});
  EXPECT_EQ(exact.lateral, 0.02e-3);
  EXPECT_EQ(exact.axis, 0.1 * M_PI / 180);
  // the lab's encoders (a 6e-6 rad resolution, 1.7e-6 rad rms): still those
  EncoderConfig lab;
  lab.resolution = 6e-6;
  const SettleTolerances quantised = settle_tolerances(w.model, w.q_start, n, lab);
  EXPECT_EQ(quantised.lateral, exact.lateral);
  EXPECT_EQ(quantised.axis, exact.axis);
  // noise: four times the Monte-Carlo rms of 20000 noisy reads where that
  // is more than the fixed tolerance, and beyond it at most 3.4e-4 of the
  // reads (a 2-D Gaussian's exp(-8)); 5e-5 rad turns the axis by less than
  // 0.1 deg / 4, 1e-3 rad by more
  for (const double sigma : {5e-5, 1e-3}) {
    EncoderConfig noisy;
    noisy.noise_std = sigma;
    const SettleTolerances t = settle_tolerances(w.model, w.q_start, n, noisy);
    const NoiseError mc = monte_carlo(w.model, w.q_start, n, sigma, t);
    EXPECT_NEAR(t.lateral, std::max(exact.lateral, 4 * mc.lateral_rms), 0.02 * t.lateral) << sigma;
    EXPECT_NEAR(t.axis, std::max(exact.axis, 4 * mc.axis_rms), 0.02 * t.axis) << sigma;
    EXPECT_GT(t.lateral, exact.lateral) << sigma;  // the noise exceeds the fixed 20 um
    EXPECT_LE(mc.lateral_beyond, 1e-3) << sigma;
    EXPECT_LE(mc.axis_beyond, 1e-3) << sigma;
    std::printf(
        "%.0e rad: lateral %.1f um (Monte Carlo 4 x %.2f um), axis %.4f deg (4 x %.4f deg); "
        "beyond: %.5f, %.5f of the reads\n",
        sigma, t.lateral * 1e6, mc.lateral_rms * 1e6, t.axis * 180 / M_PI, mc.axis_rms * 180 / M_PI,
        mc.lateral_beyond, mc.axis_beyond);
  }
}

TEST(ApproachSettle, SettlesAndPrintsWithEncoderNoiseUpToFiveTimesTenToTheMinusFive) {
  for (const double noise : {2e-5, 5e-5}) {
    for (const bool plus : {true, false}) {
      const RunResult r = run_noisy(noise, plus);
      const std::string what =
          std::string(plus ? "PPFC+" : "paper") + ", noise " + std::to_string(noise) + " rad";
      EXPECT_NE(r.metrics.outcome, Outcome::approach_failed) << what;
      // within 1.5 times the settle time measured on 2026-12-24 (0.61 s for
      // PPFC+, 1.45 s for the paper's, at either noise; docs/results/trust.md)
      EXPECT_LT(approach_time(r), plus ? 0.9 : 2.15) << what;
      // PPFC+ prints the path; the paper's controller, fed the noisy
      // velocity (sqrt(2) sigma / 1 ms), loses it (docs/realism.md)
      if (plus) {
        EXPECT_EQ(r.metrics.outcome, Outcome::completed) << what;
        EXPECT_GT(r.metrics.path_coverage, 0.95) << what;
        // the noise's tracking, 0.043 mm at 2e-5 rad and 0.102 mm at 5e-5,
        // within a factor 1.5 either way
        const double measured = noise < 3e-5 ? 0.043 : 0.102;
        EXPECT_LT(r.metrics.tracking_rms_mm, 1.48 * measured) << what;
        EXPECT_GT(r.metrics.tracking_rms_mm, measured / 1.48) << what;
      }
      std::printf("%s: %s after an approach of %.2f s, tracking rms %.4f mm\n", what.c_str(),
                  outcome_text(r.metrics.outcome), approach_time(r), r.metrics.tracking_rms_mm);
    }
  }
}

}  // namespace
}  // namespace ppfc::app
