// Time per forward_kinematics and position_jacobian_derivative call on the
// Panda print-head model: precomputed random poses, median over repetitions.
// usage: ppfc-bench-kinematics [urdf] [poses]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "ppfc/robot_model.hpp"

namespace {

constexpr int kRepetitions = 7;

struct Timing {
  double median_ns, min_ns;
};

// runs body(k) for every pose k, kRepetitions times; ns per call
template <class Body>
Timing time_per_call(int poses, Body body) {
  std::vector<double> ns;
  for (int rep = 0; rep < kRepetitions; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < poses; ++k) body(k);
    const auto stop = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / poses);
  }
  std::sort(ns.begin(), ns.end());
  return {ns[ns.size() / 2], ns.front()};
}

}  // namespace

int main(int argc, char** argv) {
  const std::string urdf =
      argc > 1 ? argv[1] : std::string(PPFC_SOURCE_DIR "/assets/panda/panda_printhead.urdf");
  const int poses = argc > 2 ? std::stoi(argv[2]) : 1000000;
  try {
    const ppfc::RobotModel model =
        ppfc::RobotModel::from_urdf_file(urdf, "panda_link0", "panda_tool");
    const int n = model.dof();

    // random poses within the limits and random joint velocities
    std::mt19937 rng(42);
    Eigen::MatrixXd q(n, poses), qd(n, poses);
    for (int k = 0; k < poses; ++k) {
      for (int i = 0; i < n; ++i) {
        q(i, k) = std::uniform_real_distribution<double>(model.q_min()[i], model.q_max()[i])(rng);
        qd(i, k) =
            std::uniform_real_distribution<double>(-model.qd_max()[i], model.qd_max()[i])(rng);
      }
    }

    ppfc::Kinematics kin(n);
    Eigen::Matrix3Xd djp(3, n);
    double sink = 0.0;  // keeps the results alive
    const Timing fk = time_per_call(poses, [&](int k) {
      ppfc::forward_kinematics(model, q.col(k), kin);
      sink += kin.p.x() + kin.J(0, n - 1);
    });
    ppfc::forward_kinematics(model, q.col(0), kin);
    const Timing dj = time_per_call(poses, [&](int k) {
      ppfc::position_jacobian_derivative(kin, qd.col(k), djp);
      sink += djp(0, 0);
    });
    const Timing both = time_per_call(poses, [&](int k) {
      ppfc::forward_kinematics(model, q.col(k), kin);
      ppfc::position_jacobian_derivative(kin, qd.col(k), djp);
      sink += djp(0, 0) + kin.p.x();
    });

    std::printf("%s, %d joints, %d poses, median (min) of %d runs\n", urdf.c_str(), n, poses,
                kRepetitions);
    std::printf("%-40s %10s %10s\n", "call", "ns/call", "min");
    std::printf("%-40s %10.1f %10.1f\n", "forward_kinematics (p, R, J)", fk.median_ns, fk.min_ns);
    std::printf("%-40s %10.1f %10.1f\n", "position_jacobian_derivative (19b)", dj.median_ns,
                dj.min_ns);
    std::printf("%-40s %10.1f %10.1f\n", "both", both.median_ns, both.min_ns);
    std::printf("(checksum %.6g)\n", sink);
  } catch (const ppfc::Error& e) {
    std::fprintf(stderr, "ppfc-bench-kinematics: %s\n", e.what());
    return 1;
  }
  return 0;
}
