// The generated forearm's wound (1 mm deep, 12 mm radius) through the lab
// preset's depth camera (scenarios/realism/lab.yaml: 0.5 mm samples, fits
// within 5 mm): the rebuilt surface's depth at the wound's centre against
// the true skin's, noise-free, with each sample moved onto its plane or onto
// its quadric (scan.fit); and the wound found on the noisy scan (0.3 mm)
// against the one found on the exact skin, with and without the finder's
// smoothing (path.wound_smoothing_mm).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/random.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/scan.hpp"
#include "surface/skin.hpp"
#include "temp_files.hpp"
#include "toolpath/wound_finder.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

const std::string kScenarios = std::string(PPFC_SOURCE_DIR) + "/scenarios/";

struct ScannedForearm {
  Scenario scenario;
  Eigen::Isometry3d frame;
  std::unique_ptr<SurfaceQuery> truth, seen;
};

// the lab's scan of seed's forearm, as run/world.cpp builds it
ScannedForearm scanned(int seed, const std::vector<std::string>& sets) {
  std::vector<std::string> all = sets;
  all.push_back("seed=" + std::to_string(seed));
  ScannedForearm f;
  f.scenario =
      compose_scenario(kScenarios + "wound_fill.yaml", {kScenarios + "realism/lab.yaml"}, all);
  f.frame = skin_pose(f.scenario.skin);
  f.truth = std::make_unique<SurfaceQuery>(
      skin_mesh(f.scenario.skin, derive_seed(f.scenario.seed, 1)).transformed(f.frame));
  const SkinScan scan =
      scan_skin(f.scenario.scan, *f.truth, f.frame, derive_seed(f.scenario.seed, 3));
  f.seen = std::make_unique<SurfaceQuery>(scan.surface);
  return f;
}

// the rebuilt surface over the true skin at the wound's centre, m
double centre_error(const ScannedForearm& f) {
  const auto a = SkinChart(*f.seen, f.frame).at(Eigen::Vector2d::Zero());
  const auto b = SkinChart(*f.truth, f.frame).at(Eigen::Vector2d::Zero());
  EXPECT_TRUE(a && b);
  return a->point.z() - b->point.z();
}

TEST(ScanWound, AQuadricKeepsTheWoundsDepthWhereAPlaneFlattensIt) {
  const std::vector<std::string> free = {"scan.noise_std_mm=0"};
  std::vector<std::string> plane = free, quadric = free;
  plane.push_back("scan.fit=plane");
  quadric.push_back("scan.fit=quadric");
  const double by_plane = centre_error(scanned(1, plane));
  const double by_quadric = centre_error(scanned(1, quadric));
  std::printf("rebuilt over the true skin at the wound's centre: plane %+.4f mm, quadric %+.4f\n",
              by_plane * 1e3, by_quadric * 1e3);
  // a plane fit over 5 mm of a bowl 12 mm wide lies well above its bottom
  // (measured +0.198 mm); the quadric holds the bowl's curvature
  EXPECT_GT(by_plane, 0.1e-3);
  EXPECT_LT(std::abs(by_quadric), 0.03e-3);
}

// the edge found on the scan against the exact skin's (m); a negative value
// when the search fails on the scan
double found_edge(const ScannedForearm& f, double grid, double smoothing) {
  WoundSearch exact_search;
  const FoundWound exact = find_wound(SkinChart(*f.truth, f.frame), exact_search);
  WoundSearch search;
  search.grid_spacing = grid;
  search.smoothing = smoothing;
  try {
    return edge_rms_distance(find_wound(SkinChart(*f.seen, f.frame), search).region, exact.region,
                             5e-5);
  } catch (const Error&) {
    return -1.0;
  }
}

TEST(ScanWound, TheFinderSmoothsANoisyScanAndFindsTheWoundsEdge) {
  for (int seed : {1, 4, 5}) {
    const ScannedForearm f = scanned(seed, {"scan.fit=quadric"});
    const double raw = found_edge(f, 0.5e-3, 0.0), smooth = found_edge(f, 1e-3, 1.4e-3);
    std::printf("seed %d: the edge on the noisy scan, as read %.3f mm, smoothed %.3f mm\n", seed,
                raw * 1e3, smooth * 1e3);
    // as read, the noise reaches the searched square's edge (measured on all three)
    EXPECT_LT(raw, 0.0) << "seed " << seed;
    // smoothed over 1.4 mm on a 1 mm grid: within half a bead (measured 0.20-0.30 mm)
    EXPECT_GE(smooth, 0.0) << "seed " << seed;
    EXPECT_LT(smooth, 0.5e-3) << "seed " << seed;
  }
}

TEST(ScanWound, SmoothingLeavesTheSkinsCurvatureAndANoiseFreeWound) {
  // a curved skin without a depression stays without one: the bending
  // leaves a quadric alone
  const ppfc::test::TestSkin bowl_free(
      [](double x, double y) { return 8.0 * x * x + 3.0 * x * y - 5.0 * y * y + 0.1 * x; }, 0.03,
      0.5e-3);
  WoundSearch search;
  search.search_radius = 0.02;
  search.smoothing = 1.4e-3;
  EXPECT_NE(ppfc::test::error_of([&] {
              find_wound(bowl_free.chart, search);
            }).find("no skin lies more than 0.1 mm below"),
            std::string::npos);
  // the forearm's wound on the exact skin, smoothed: the edge stays (0.3 mm)
  const ScannedForearm f = scanned(1, {"scan.noise_std_mm=0", "scan.fit=quadric"});
  const FoundWound exact = find_wound(SkinChart(*f.truth, f.frame), WoundSearch{});
  WoundSearch smooth;
  smooth.smoothing = 1.4e-3;
  smooth.grid_spacing = 1e-3;
  const FoundWound found = find_wound(SkinChart(*f.truth, f.frame), smooth);
  const double edge = edge_rms_distance(found.region, exact.region, 5e-5);
  std::printf("exact skin, smoothed over 1.4 mm: edge %.3f mm, depth %.3f mm against %.3f\n",
              edge * 1e3, found.max_depth * 1e3, exact.max_depth * 1e3);
  EXPECT_LT(edge, 0.3e-3);
  EXPECT_NEAR(found.max_depth, exact.max_depth, 0.1e-3);
}

}  // namespace
}  // namespace ppfc::app
