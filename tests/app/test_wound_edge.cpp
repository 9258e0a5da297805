// The wound's edge found on a faceted surface against an edge known
// independently: the analytic forearm's wound (depth D (1 - r^2 / R^2)^3 on
// the elliptic cylinder z = b sqrt(1 - y^2 / a^2), so its edge at threshold t
// is the circle r = R sqrt(1 - (t / D)^(1/3))) as meshes of 1 mm cells placed
// every way against the finder's nodes, and the generated forearm scanned
// every 1 mm (the default scan, noise-free) against the edge the same search
// finds on the exact skin.

#include <gtest/gtest.h>

#include <cmath>

#include "common/random.hpp"
#include "surface/scan.hpp"
#include "surface/skin.hpp"
#include "toolpath/wound_finder.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::circle_polygon;

// the analytic forearm's top, its wound centred on `c` (m)
double forearm_top(double x, double y, const Eigen::Vector2d& c) {
  const double a = 0.035, b = 0.030, depth = 1e-3, radius = 0.012;
  const double q = ((x - c.x()) * (x - c.x()) + (y - c.y()) * (y - c.y())) / (radius * radius);
  const double wound = q < 1.0 ? depth * (1.0 - q) * (1.0 - q) * (1.0 - q) : 0.0;
  return b * std::sqrt(1.0 - (y - c.y()) * (y - c.y()) / (a * a)) - wound;
}

TEST(WoundEdge, OneMillimetreFacetsGiveTheAnalyticEdgeWhereverTheyLie) {
  // a mesh of 1 mm cells, its vertices on the analytic skin, the wound's
  // centre on a vertex, a quarter and half a cell from one: the finder's
  // grid of 0.5 mm read these facets' kinks as curvature (the edge 0.80 mm
  // rms off with the centre on a vertex, no depression found at half a cell)
  const double edge_radius = 0.012 * std::sqrt(1.0 - std::cbrt(0.3));
  for (double offset : {0.0, 0.25e-3, 0.5e-3}) {
    const Eigen::Vector2d c(offset, offset);
    const ppfc::test::TestSkin skin([&](double x, double y) { return forearm_top(x, y, c); }, 0.025,
                                    1e-3);
    WoundSearch search;
    search.centre = c;
    const FoundWound found = find_wound(skin.chart, search);
    EXPECT_NEAR(found.facet_size, 1e-3, 1e-9);
    EXPECT_NEAR(found.grid_spacing, 1e-3, 1e-9);
    const PrintRegion exact = make_region({circle_polygon(c, edge_radius, 4000)}, "analytic");
    // measured 0.014, 0.030, 0.033 mm
    EXPECT_LT(edge_rms_distance(found.region, exact, 5e-5), 0.05e-3) << "offset " << offset;
    EXPECT_NEAR(found.max_depth, 1e-3, 0.02e-3) << "offset " << offset;
  }
}

TEST(WoundEdge, TheDefaultScanFindsTheExactSkinsEdge) {
  // the generated forearm (its bumps of seed 1, as scenarios/wound.yaml
  // draws them) and the default scan: 1 mm spacing, plane fits of 2.5 mm,
  // no noise. Before the grid followed the facets: 67 mm^2, 2.415 mm rms
  const SkinParams skin;
  const Eigen::Isometry3d frame = skin_pose(skin);
  const SurfaceQuery truth(skin_mesh(skin, derive_seed(1, 1)).transformed(frame));
  ScanParams scan;
  scan.enabled = true;
  const SurfaceQuery seen(scan_skin(scan, truth, frame, derive_seed(1, 3)).surface);
  const FoundWound exact = find_wound(SkinChart(truth, frame), WoundSearch{});
  const FoundWound found = find_wound(SkinChart(seen, frame), WoundSearch{});
  EXPECT_NEAR(found.grid_spacing, 1e-3, 1e-6);  // the scan's cells, moved a little by its fits
  const double rms = edge_rms_distance(found.region, exact.region, 1e-4);
  EXPECT_LT(rms, 0.5e-3);
  // measured 0.288 mm: the scan's 2.5 mm plane fits raise the wound's floor
  // and lower its rim (its depth 0.94 mm against 1.07), the region 145.8 mm^2
  // against 158.4 in the plane
  EXPECT_NEAR(rms, 0.288e-3, 0.02e-3);
  EXPECT_NEAR(polygons_area(found.region.loops), 145.8e-6, 1.5e-6);
  EXPECT_NEAR(polygons_area(exact.region.loops), 158.4e-6, 1.5e-6);
}

}  // namespace
}  // namespace ppfc::app
