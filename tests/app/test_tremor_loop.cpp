// The patient's tremor in closed loop, against a prediction made here from
// the skin's motion and the loops' responses:
//   - the true gap: the rangefinder sees the skin move along the nozzle, and
//     the layer-height loop (eq. 22, u = k (h - h_d) every 10 ms) follows it
//     only below its gain: the gap error is the motion along the axis through
//     the sampled loop's sensitivity, e_k+1 = (1 - k dt) e_k - (d_k+1 - d_k);
//   - the bead's placement: nothing the robot reads sees the skin move
//     sideways, so the bead lands off its line by the motion across the
//     line at each deposit.
// The motion is the tremor the run had (SkinMotion, whose rms and band
// test_skin_motion.cpp checks against a DFT of its own); each prediction
// adds the run without tremor in quadrature (the sensor's noise, the
// controller's own error).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "metrics/polyline_distance.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/overlay.hpp"
#include "scenario/scenario_loader.hpp"

namespace ppfc::app {
namespace {

using Eigen::Vector3d;

const std::string kSource = PPFC_SOURCE_DIR;

Scenario short_scenario(const std::vector<std::string>& sets, bool plus) {
  Scenario s = load_scenario(kSource + "/scenarios/short.yaml");
  if (plus) apply_overlay(s, kSource + "/scenarios/tuned/plus.yaml");
  for (const char* set : {"calibration.translation_mm=[0,0,0]", "calibration.rotation_deg=[0,0,0]"})
    apply_override_string(s, set);
  for (const std::string& set : sets) apply_override_string(s, set);
  validate_scenario(s, "test");
  return s;
}

struct TremorRun {
  World world;
  RunResult result;
};

TremorRun run(const Scenario& s) {
  TremorRun r{build_world(s), {}};
  RunOptions options;
  options.quiet = true;
  options.keep_trace = true;
  r.result = run_world(r.world, options);
  return r;
}

// the sampled layer loop's gap error over the printed steps, driven by the
// skin's motion along each step's nozzle axis: its rms (mm). The loop reads
// the gap e_k at t_k and commands u_k = k e_k towards the skin; the joint
// velocity interface ramps each command in over the next period from the one
// before (sim/command_stream.hpp) and the robot's loop follows the ramp's
// integral exactly (sim/joint_controller.hpp), so the nozzle moves by
// dt (u_k-1 + u_k) / 2 in the period
double predicted_gap_rms_mm(const TremorRun& r, double gain) {
  const std::vector<TraceRow>& trace = r.result.trace;
  double e = 0, before = 0, sum = 0;
  int n = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const double dt = trace[i].t - trace[i - 1].t;
    const Vector3d move = r.world.skin_motion.displacement(trace[i].t) -
                          r.world.skin_motion.displacement(trace[i - 1].t);
    // the skin moving along the nozzle's axis (away from it) opens the gap
    const double next = e - 0.5 * gain * dt * (e + before) + move.dot(trace[i].n);
    before = e;
    e = next;
    if (!trace[i].extruding) continue;
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / n) * 1e3;
}

// the skin's motion across the intended path at each deposit: its rms (mm)
double predicted_placement_rms_mm(const TremorRun& r) {
  const IntendedPath& intended = r.world.intended;
  const PolylineDistance path(intended.points);
  double sum = 0;
  for (const DepositPoint& d : r.result.deposit) {
    const PolylinePoint c = path.closest(d.point);
    const int k = c.segment;
    const Vector3d along = (intended.points.col(k + 1) - intended.points.col(k)).normalized();
    const Vector3d across = intended.normals.col(k).cross(along).normalized();
    // the bead lands where the nozzle is less the skin's move
    sum += std::pow(r.world.skin_motion.displacement(d.t).dot(across), 2);
  }
  return std::sqrt(sum / r.result.deposit.size()) * 1e3;
}

double quadrature(double a, double b) { return std::sqrt(a * a + b * b); }

TEST(TremorLoop, TheGapAndThePlacementMoveAsTheLoopsLetTheTremorThrough) {
  // PPFC+ (k 25 1/s), the short raster: 20 um rms of tremor across the arm
  // and along the nozzle, in the physiological band
  const std::vector<std::string> tremor = {"patient.tremor_rms_mm=[0,0.02,0.02]",
                                           "patient.tremor_band_hz=[6,12]"};
  const Scenario still = short_scenario({}, true), shaking = short_scenario(tremor, true);
  const TremorRun a = run(still), b = run(shaking);
  ASSERT_EQ(a.result.metrics.outcome, Outcome::completed);
  ASSERT_EQ(b.result.metrics.outcome, Outcome::completed);
  const RunMetrics &base = a.result.metrics, &m = b.result.metrics;
  const double gap =
      quadrature(base.true_gap_rms_error_mm, predicted_gap_rms_mm(b, shaking.layer_height.gain));
  const double placement = quadrature(base.bead_placement_rms_mm, predicted_placement_rms_mm(b));
  RecordProperty("true_gap_rms_error_mm", std::to_string(m.true_gap_rms_error_mm));
  RecordProperty("predicted_true_gap_rms_mm", std::to_string(gap));
  RecordProperty("bead_placement_rms_mm", std::to_string(m.bead_placement_rms_mm));
  RecordProperty("predicted_bead_placement_rms_mm", std::to_string(placement));
  std::printf(
      "true gap rms %.5f mm (predicted %.5f, without tremor %.5f); bead placement rms "
      "%.5f mm (predicted %.5f, without tremor %.5f)\n",
      m.true_gap_rms_error_mm, gap, base.true_gap_rms_error_mm, m.bead_placement_rms_mm, placement,
      base.bead_placement_rms_mm);
  EXPECT_NEAR(m.true_gap_rms_error_mm, gap, 0.1 * gap);
  EXPECT_NEAR(m.bead_placement_rms_mm, placement, 0.1 * placement);
  EXPECT_EQ(m.nozzle_contacts, 0);
}

}  // namespace
}  // namespace ppfc::app
