#pragma once

// What the series-elastic joints' tests share (test_elastic.cpp,
// test_elastic_closed_loop.cpp): elastic scenes, Franka's motor inertias, the
// nominal springs, the joint loop, the fastest spring mode and the fixture.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "ppfc/error.hpp"
#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "sim/elastic_joints.hpp"
#include "sim/elastic_modes.hpp"
#include "sim/joint_controller.hpp"
#include "sim/mujoco_handles.hpp"
#include "sim/plant.hpp"
#include "sim/scene.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {

using Eigen::MatrixXd;
using Eigen::VectorXd;

inline std::string scene_file() {
  return std::string(PPFC_SOURCE_DIR) + "/scenes/panda_printhead.xml";
}
inline const std::string kShort = std::string(PPFC_SOURCE_DIR) + "/scenarios/short.yaml";

// Franka's reflected motor inertias (kg m^2): with them the joint loop on
// the motors is stable at 10 Hz (sim/elastic_modes.hpp)
inline const std::vector<double> kFrankaInertia = {0.6057, 0.6057, 0.4625, 0.4625,
                                                   0.2055, 0.2055, 0.2055};
// the elastic nominal run's springs (Nm/rad)
inline const std::vector<double> kNominalStiffness = {1.5e4, 1.5e4, 1.5e4, 1.5e4, 5e3, 5e3, 5e3};

inline ModelPtr elastic_scene(const std::vector<double>& stiffness,
                              const std::vector<double>& damping,
                              const std::vector<double>& inertia) {
  SceneLayout layout;
  layout.elasticity = {stiffness, damping, inertia};
  return load_scene(scene_file(), "", layout);
}

inline JointController joint_loop(const Plant& plant, double bandwidth_hz = 10.0) {
  return JointController(joint_controller_config(plant, bandwidth_hz, 1.0, 0.01, 0.0, 0.8));
}

// the largest eigenvalue of K x = w^2 M x over the model's dofs at the plant's state
inline double fastest_spring_rate(const Plant& plant) {
  const mjModel* m = plant.model();
  MatrixXd mass(m->nv, m->nv), stiffness = MatrixXd::Zero(m->nv, m->nv);
  mj_fullM(m, mass.data(), plant.data()->qM);
  for (int j = 0; j < m->njnt; ++j) stiffness(j, j) = m->jnt_stiffness[j];
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> modes(stiffness, mass);
  return std::sqrt(modes.eigenvalues().maxCoeff());
}

class Elastic : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { install_mujoco_error_handler(); }
};

}  // namespace ppfc::app
