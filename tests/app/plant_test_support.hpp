#pragma once

// What the plant's tests share (test_plant.cpp, test_joint_loop.cpp,
// test_plant_rangefinder.cpp): the scene, the Panda's limits of docs/panda.md
// typed in again on the test side, tiny skin meshes as binary STL, the joint
// loop of the scenario's defaults and the fixture.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "ppfc/robot_model.hpp"
#include "scenario/scenario.hpp"
#include "sim/command_stream.hpp"
#include "sim/friction.hpp"
#include "sim/joint_controller.hpp"
#include "sim/joint_loop.hpp"
#include "sim/mujoco_handles.hpp"
#include "sim/plant.hpp"
#include "sim/scene.hpp"
#include "test_support.hpp"

namespace ppfc::app {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

inline std::string scene_file() {
  return std::string(PPFC_SOURCE_DIR) + "/scenes/panda_printhead.xml";
}

// ---- the Panda's limits of docs/panda.md, typed in again on the test side ----

constexpr std::array<double, 7> kQMin = {-2.8973, -1.7628, -2.8973, -3.0718,
                                         -2.8973, -0.0175, -2.8973};
constexpr std::array<double, 7> kQMax = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
constexpr std::array<double, 7> kQdMax = {2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100};
constexpr std::array<double, 7> kTauMax = {87, 87, 87, 87, 12, 12, 12};
constexpr std::array<double, 7> kQddMax = {15, 7.5, 10, 12.5, 15, 20, 20};
constexpr std::array<double, 7> kJerkMax = {7500, 3750, 5000, 6250, 7500, 10000, 10000};

// ---- tiny meshes for the skin, as binary STL ----

struct TestMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<int, 3>> faces;
};

inline std::string binary_stl(const TestMesh& mesh) {
  std::string out(80, ' ');
  const auto put = [&out](const void* p, std::size_t n) {
    out.append(static_cast<const char*>(p), n);
  };
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.faces.size());
  put(&count, 4);
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]],
                          &c = mesh.vertices[f[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    put(n.data(), 12);
    for (const Eigen::Vector3f* v : {&a, &b, &c}) put(v->data(), 12);
    const std::uint16_t attribute = 0;
    put(&attribute, 2);
  }
  return out;
}

// a closed box [-h, h]^2 x [-depth, 0]: its top face is the skin frame's z = 0
inline TestMesh flat_box(float h = 0.15f, float depth = 0.02f) {
  TestMesh m;
  for (float z : {-depth, 0.0f}) {
    m.vertices.push_back({-h, -h, z});
    m.vertices.push_back({h, -h, z});
    m.vertices.push_back({h, h, z});
    m.vertices.push_back({-h, h, z});
  }
  m.faces = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
             {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return m;
}

// an open bowl: a flat bottom disc of radius r0 at z = 0 and a wall rising to
// a rim of radius r1 at z = height; its convex hull would be hit at the rim
inline TestMesh open_bowl(float r0 = 0.02f, float r1 = 0.06f, float height = 0.04f, int sides = 24,
                          int rings = 6) {
  TestMesh m;
  m.vertices.push_back({0, 0, 0});
  for (int i = 0; i <= rings; ++i) {
    const double s = double(i) / rings;  // 0: bottom edge, 1: rim
    const double r = r0 + (r1 - r0) * s, z = height * s * s;
    for (int j = 0; j < sides; ++j) {
      const double phi = 2 * M_PI * j / sides;
      m.vertices.push_back({float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)});
    }
  }
  const auto ring = [sides](int i, int j) { return 1 + i * sides + (j % sides); };
  for (int j = 0; j < sides; ++j) m.faces.push_back({0, ring(0, j), ring(0, j + 1)});
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      m.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return m;
}

// distance along the ray (o, d) to the plane through c with normal n
inline double ray_plane(const Vector3d& o, const Vector3d& d, const Vector3d& c,
                        const Vector3d& n) {
  return n.dot(c - o) / n.dot(d);
}

// a wavy cap over [-h, h]^2 with n x n vertices: 2 (n - 1)^2 faces
inline TestMesh wavy_cap(int n, float h = 0.06f) {
  TestMesh m;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -h + 2.0 * h * i / (n - 1), y = -h + 2.0 * h * j / (n - 1);
      m.vertices.push_back(
          {float(x), float(y),
           float(-4 * (x * x + y * y) + 1e-3 * std::sin(200 * x) * std::cos(150 * y))});
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = (i + 1) * n + j, c = (i + 1) * n + j + 1, d = i * n + j + 1;
      m.faces.push_back({a, b, c});
      m.faces.push_back({a, c, d});
    }
  }
  return m;
}

// the joint loop of the scenario's defaults on this plant
inline JointController make_controller(const Plant& plant,
                                       double bandwidth_hz = Scenario().sim.joint_bandwidth_hz,
                                       double latency = 0.0) {
  const Scenario defaults;
  return JointController(joint_controller_config(plant, bandwidth_hz,
                                                 defaults.sim.joint_damping_ratio, 0.01, latency,
                                                 defaults.sim.friction_compensation));
}

class PlantTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { install_mujoco_error_handler(); }

  static Plant plant_with_skin(const TestMesh& skin, const Isometry3d& pose,
                               const Vector3d& offset = Vector3d::Zero()) {
    return Plant(load_scene(scene_file(), binary_stl(skin), pose, offset));
  }
  static Plant plant_without_skin(const Vector3d& offset = Vector3d::Zero()) {
    return Plant(load_scene(scene_file(), "", Isometry3d::Identity(), offset));
  }

  // the ready pose's tool, with the skin frame's top 7 cm below the nozzle
  static Isometry3d box_pose_below_ready_tool() {
    const RobotModel model = test::panda_model();
    Kinematics kin(model.dof());
    forward_kinematics(model, test::panda_ready_pose(), kin);
    Isometry3d pose = Isometry3d::Identity();
    pose.translation() = kin.p - Vector3d(0, 0, 0.07);
    return pose;
  }
};

}  // namespace ppfc::app
