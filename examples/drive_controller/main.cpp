// drive_controller: ppfc::controller alone, without a simulator. The Panda
// follows its joint velocity command exactly (q += dt qd each control period);
// the path is an S over 24 mm of a flat surface under the tool, planned on the
// surface as a camera saw it, 1 mm nearer than it is, so the layer-height
// controller must close that error while the PPFC follows the path.
//
//   drive_controller PANDA_URDF   (<prefix>/share/ppfc/assets/panda/panda_printhead.urdf)
//
// Exit 0 when, after the first second, the tool's distance to the path stays
// below kMaxTrackingRmsMm (rms) and the layer height's error below
// kMaxGapRmsMm; 1 when not; 2 when the URDF does not load.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "ppfc/error.hpp"
#include "ppfc/external_controller.hpp"
#include "ppfc/path_following_controller.hpp"
#include "ppfc/robot_model.hpp"

namespace {

constexpr double kLayerHeight = 0.8e-3;     // h_d, m (LayerHeightGains' default)
constexpr double kCalibrationError = 1e-3;  // m: the surface lies this much farther along n
constexpr double kLength = 24e-3, kSpacing = 0.5e-3, kWave = 3e-3;  // the path, m
constexpr double kSettle = 1.0;                                     // s before the errors count
constexpr double kMaxTrackingRmsMm = 0.266;  // the paper's Table II, PPFC on its skin
constexpr double kMaxGapRmsMm = 0.05;

// the true surface: a point on it and its unit inward normal
struct Plane {
  Eigen::Vector3d point, normal;
};

// distance along the unit ray (o, d) to the plane; none when it points away
std::optional<double> range(const Plane& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double along = s.normal.dot(d);
  if (along < 1e-9) return std::nullopt;
  const double t = s.normal.dot(s.point - o) / along;
  if (t < 0) return std::nullopt;
  return t;
}

// an S over kLength from start, in the plane whose inward normal is n
ppfc::Path s_curve(const Eigen::Vector3d& start, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  const int points = static_cast<int>(kLength / kSpacing) + 1;
  Eigen::Matrix3Xd p(3, points), normals(3, points);
  for (int k = 0; k < points; ++k) {
    const double s = k * kSpacing;
    p.col(k) = start + s * e1 + kWave * std::sin(2 * M_PI * s / kLength) * e2;
    normals.col(k) = n;
  }
  return ppfc::Path(p, normals);
}

struct Errors {
  double track_sq = 0, track_max = 0, gap_sq = 0;
  int samples = 0, steps = 0, unusable = 0;
  bool completed = false;
  double rms_mm(double sum_sq) const { return 1e3 * std::sqrt(sum_sq / std::max(samples, 1)); }
};

// the kinematic loop: measure, step, integrate the command, until the path is done
Errors drive(ppfc::PathFollowingController& controller, const Plane& truth,
             const Eigen::VectorXd& q, int max_steps) {
  const double dt = controller.ocp().config().dt;
  const ppfc::Path& path = controller.ocp().path();
  ppfc::ControlInput in(controller.dof());  // what the robot measures
  ppfc::ControlOutput r(controller.dof());  // what the controller commands
  in.q = q;
  ppfc::Kinematics kin(controller.dof());
  Errors e;
  for (; e.steps < max_steps; ++e.steps) {
    forward_kinematics(controller.ocp().model(), in.q, kin);
    const std::optional<double> gap = range(truth, kin.p, kin.n);
    in.reading = {gap.value_or(0.0), gap.has_value()};
    controller.update(in, r);
    if (r.status == ppfc::StepStatus::path_complete) {
      e.completed = true;
      break;
    }
    if (r.status != ppfc::StepStatus::ok) ++e.unusable;
    if (e.steps * dt >= kSettle) {
      // (10)-(11): the tool's distance to the path at Algorithm 1's segment
      const double d = path.plane_offset(r.location.k, kin.p).norm();
      const double h = gap ? *gap - kLayerHeight : std::numeric_limits<double>::infinity();
      e.track_sq += d * d;
      e.track_max = std::max(e.track_max, d);
      e.gap_sq += h * h;
      ++e.samples;
    }
    in.qd = r.qd_command;
    in.q += dt * in.qd;
  }
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: drive_controller PANDA_URDF\n");
    return 2;
  }
  try {
    ppfc::RobotModel model = ppfc::RobotModel::from_urdf_file(argv[1], "panda_link0", "panda_tool");
    // a comfortable pose with the tool pointing down, kLayerHeight over the path's start
    Eigen::VectorXd q(7);
    q << 0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4;
    ppfc::Kinematics kin(model.dof());
    forward_kinematics(model, q, kin);
    const Eigen::Vector3d start = kin.p + kLayerHeight * kin.n;
    const Plane truth{start + kCalibrationError * kin.n, kin.n};

    ppfc::ControllerConfig config;  // Table I
    // no wall-clock cap on a solve: iterations, not this machine's load, decide the result
    config.solver.time_limit_s = std::numeric_limits<double>::infinity();
    ppfc::PathFollowingController controller(std::move(model), s_curve(start, kin.n), config,
                                             std::make_unique<ppfc::LayerHeightController>());
    const double seconds = controller.ocp().path().total_length() / config.ocp.gains.pd_dot;
    const Errors e = drive(controller, truth, q, static_cast<int>(3 * seconds / config.ocp.dt));

    const double track = e.rms_mm(e.track_sq), gap = e.rms_mm(e.gap_sq);
    std::printf("path of %.1f mm: %s after %d steps (%.2f s; %.2f s at pd_dot), %d not ok\n",
                1e3 * controller.ocp().path().total_length(),
                e.completed ? "completed" : "NOT completed", e.steps, e.steps * config.ocp.dt,
                seconds, e.unusable);
    std::printf("tracking error after %.0f s: rms %.4f mm, max %.4f mm (bound: rms < %.3f mm)\n",
                kSettle, track, 1e3 * e.track_max, kMaxTrackingRmsMm);
    std::printf("layer height error after %.0f s: rms %.4f mm (bound: < %.3f mm)\n", kSettle, gap,
                kMaxGapRmsMm);
    // every digit, for comparing a port of this loop (examples/python/drive_controller.py)
    std::printf("exact: tracking rms %.17g mm, max %.17g mm, layer height rms %.17g mm, %d steps\n",
                track, 1e3 * e.track_max, gap, e.steps);
    const bool ok = e.completed && track < kMaxTrackingRmsMm && gap < kMaxGapRmsMm;
    std::printf("%s\n", ok ? "ok" : "FAILED");
    return ok ? 0 : 1;
  } catch (const ppfc::Error& error) {
    std::fprintf(stderr, "drive_controller: %s\n", error.what());
    return 2;
  }
}
