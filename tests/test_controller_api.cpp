// The controllers' shared interface (ppfc/controller.hpp): the PPFC and the
// CLIK baseline driven through a Controller&, the state each keeps for
// itself (a reset starts over as new), and controllers as values.

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "kinematic_loop.hpp"
#include "ppfc/clik_controller.hpp"
#include "ppfc/controller.hpp"
#include "ppfc/path_following_controller.hpp"

namespace ppfc {
namespace {

constexpr double kDt = 0.01;  // s, both controllers' default period

// iterations, not the machine's speed, decide every step (no wall-clock cap)
ControllerConfig uncapped() {
  ControllerConfig config;
  config.solver.time_limit_s = std::numeric_limits<double>::infinity();
  return config;
}

// every command of `steps` periods on the kinematic plant of the curved
// path, through the base interface only
std::vector<Eigen::VectorXd> commands(Controller& controller, const test::CurvedPathCase& c,
                                      int steps) {
  ControlInput in(controller.dof());
  ControlOutput out(controller.dof());
  in.q = c.q_start;
  Kinematics kin(controller.dof());
  std::vector<Eigen::VectorXd> sent;
  for (int step = 0; step < steps; ++step) {
    forward_kinematics(c.model, in.q, kin);
    const std::optional<double> gap = c.scene.range(kin.p, kin.n);
    in.reading = {gap.value_or(0.0), gap.has_value()};
    if (controller.update(in, out) == StepStatus::path_complete) break;
    sent.push_back(out.qd_command);
    in.qd = out.qd_command;
    in.q += kDt * in.qd;
  }
  return sent;
}

TEST(ControllerInterface, AResetStartsOverAsANewController) {
  // what each controller carries between periods (the PPFC's u_0, warm
  // start, segment and QP active set; CLIK's reference) is its own, so a
  // reset must clear all of it: the same commands as a new one, bit for bit
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::make_unique<PathFollowingController>(
      c.model, c.path, uncapped(), std::make_unique<LayerHeightController>()));
  controllers.push_back(std::make_unique<ClikController>(
      c.model, c.path, ClikGains{}, std::make_unique<LayerHeightController>()));
  for (const std::unique_ptr<Controller>& controller : controllers) {
    const std::vector<Eigen::VectorXd> first = commands(*controller, c, 300);
    ASSERT_EQ(first.size(), 300u);
    controller->reset();
    const std::vector<Eigen::VectorXd> again = commands(*controller, c, 300);
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      ASSERT_TRUE(again[i] == first[i]) << "step " << i;
    }
    // and the commands moved the tool: the comparison is not of zeros
    EXPECT_GT(first[150].norm(), 1e-3);
  }
}

TEST(ControllerMoves, AMovedControllerStepsAsOneThatNeverMoved) {
  // into a std::vector, which moves its elements again each time it grows,
  // and by move assignment: each steps as a controller built in place,
  // bit for bit. (When the controller held its Ocp by value, the solver of
  // a moved one still referred to the Ocp of the one it was moved from,
  // freed by then: AddressSanitizer reported a heap-use-after-free here.)
  const test::CurvedPathCase c = test::calibrated_curved_path_case();
  auto make = [&] {
    return PathFollowingController(c.model, c.path, uncapped(),
                                   std::make_unique<LayerHeightController>());
  };
  PathFollowingController in_place = make();  // never moved (guaranteed elision)
  const std::vector<Eigen::VectorXd> expected = commands(in_place, c, 200);
  ASSERT_EQ(expected.size(), 200u);

  std::vector<PathFollowingController> moved;
  for (int i = 0; i < 5; ++i) moved.push_back(make());
  PathFollowingController assigned = make();
  assigned = std::move(moved.back());
  moved.pop_back();
  std::vector<PathFollowingController*> all = {&assigned};
  for (PathFollowingController& controller : moved) all.push_back(&controller);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::vector<Eigen::VectorXd> got = commands(*all[k], c, 200);
    ASSERT_EQ(got.size(), expected.size()) << "controller " << k;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_TRUE(got[i] == expected[i]) << "controller " << k << " step " << i;
    }
  }

  // the same for the baseline, which refers to nothing of its own
  auto make_clik = [&] {
    return ClikController(c.model, c.path, ClikGains{}, std::make_unique<LayerHeightController>());
  };
  ClikController clik_in_place = make_clik();
  const std::vector<Eigen::VectorXd> clik_expected = commands(clik_in_place, c, 200);
  std::vector<ClikController> cliks;
  for (int i = 0; i < 3; ++i) cliks.push_back(make_clik());
  for (ClikController& clik : cliks) {
    const std::vector<Eigen::VectorXd> got = commands(clik, c, 200);
    ASSERT_EQ(got.size(), clik_expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i] == clik_expected[i]);
  }
}

}  // namespace
}  // namespace ppfc
