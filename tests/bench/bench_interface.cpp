// The robot's joint velocity interface as the PPFC sees it: from a command
// sent every 10 ms to the joint velocity the MuJoCo Panda reaches. Each joint
// is commanded a sinusoid of 0.05 rad/s (the joint speeds of printing) at one
// frequency, every joint at once, sent every 10 ms as the value wanted at the
// end of that period (what model (1) assumes); the measured velocity, sampled
// every physics step, is fitted with a sinusoid of the same frequency. The
// gain is its amplitude over the command's, the delay its lag behind the
// command, both for the joint where they are worst. Simulated time only: the
// numbers do not depend on the machine.
//
// usage: ppfc-bench-interface [--friction-compensation F]
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "scenario/scenario.hpp"
#include "sim/joint_controller.hpp"
#include "sim/plant.hpp"
#include "sim/scene.hpp"

namespace {

using namespace ppfc::app;

struct Response {
  double gain = 1.0;   // worst |gain - 1| over the joints, as the gain
  double delay = 0.0;  // s, the largest over the joints
};

Response respond(double bandwidth_hz, double latency_ms, double compensation, double hz) {
  const Scenario defaults;
  Plant plant(load_scene(std::string(PPFC_SOURCE_DIR) + "/scenes/panda_printhead.xml", "",
                         Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero()));
  const Eigen::VectorXd q0 =
      Eigen::Map<const Eigen::VectorXd>(defaults.robot.initial_q.data(), plant.dof());
  plant.reset(q0);
  const double period = defaults.controller.dt_ms * 1e-3;
  JointController joints(joint_controller_config(plant, bandwidth_hz,
                                                 defaults.sim.joint_damping_ratio, period,
                                                 latency_ms * 1e-3, compensation));
  joints.reset(plant.q(), plant.bias_forces());
  const double amplitude = 0.05, settle = 1.0, duration = settle + std::max(3.0 / hz, 1.0);
  const double dt = plant.timestep();
  const int steps = static_cast<int>(std::lround(duration / dt));
  const int every = static_cast<int>(std::lround(period / dt));
  // least squares of qd_j(t) ~ a sin(w t) + b cos(w t) + c after settling
  const double w = 2 * M_PI * hz;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 7> rhs = Eigen::Matrix<double, 3, 7>::Zero();
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    if (k % every == 0) {
      joints.set_velocity_command(
          Eigen::VectorXd::Constant(7, amplitude * std::sin(w * (t + period))));
    }
    step_robot(plant, joints);
    const double t1 = plant.time();
    if (t1 < settle) continue;
    const Eigen::Vector3d basis(std::sin(w * t1), std::cos(w * t1), 1.0);
    normal += basis * basis.transpose();
    rhs += basis * plant.qd().transpose();
  }
  const Eigen::Matrix<double, 3, 7> fit = normal.ldlt().solve(rhs);
  Response r;
  for (int j = 0; j < 7; ++j) {
    const double gain = std::hypot(fit(0, j), fit(1, j)) / amplitude;
    // a sin(w t) + b cos(w t) = g sin(w (t - delay))
    const double delay = -std::atan2(fit(1, j), fit(0, j)) / w;
    if (std::abs(gain - 1) > std::abs(r.gain - 1)) r.gain = gain;
    r.delay = std::max(r.delay, delay);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  double compensation = Scenario().sim.friction_compensation;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--friction-compensation") == 0) compensation = std::atof(argv[i + 1]);
  }
  const double frequencies[] = {0.5, 1, 2, 5, 10, 20};
  std::printf(
      "joint velocity interface, friction compensation %.2f: gain / delay (ms) of the "
      "worst joint\n\n| joint loop | latency |",
      compensation);
  for (double f : frequencies) std::printf(" %g Hz |", f);
  std::printf("\n|---|---|");
  for (std::size_t i = 0; i < sizeof frequencies / sizeof *frequencies; ++i) std::printf("---|");
  std::printf("\n");
  for (double bandwidth : {5.0, 10.0, 30.0, 100.0}) {
    for (double latency : {0.0, 3.0}) {
      std::printf("| %g Hz | %g ms |", bandwidth, latency);
      for (double f : frequencies) {
        const Response r = respond(bandwidth, latency, compensation, f);
        std::printf(" %.3f / %.1f |", r.gain, r.delay * 1e3);
      }
      std::printf("\n");
    }
  }
  return 0;
}
