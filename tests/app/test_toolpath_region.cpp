// The print region: its area and perimeter on the skin against closed forms
// (a flat and a tilted plane, a hole), the outline CSV and its located
// errors, and the rms distance between two edges.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "temp_files.hpp"
#include "toolpath/outline_csv.hpp"
#include "toolpath/region.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::circle_polygon;
using ppfc::test::rectangle_polygon;
using ppfc::test::TestSkin;

TEST(PrintRegion, AreaAndPerimeterOfASquareOnAFlatSkin) {
  const TestSkin skin([](double, double) { return 0.0; }, 0.03, 1e-3);
  const PrintRegion r = make_region({rectangle_polygon(-0.004, -0.0035, 0.006, 0.0065)}, "test");
  const RegionMeasure m = measure_region(r, skin.chart, 1e-4);
  EXPECT_NEAR(m.area, 1e-4, 1e-12);
  EXPECT_NEAR(m.planar_area, 1e-4, 1e-12);
  EXPECT_NEAR(m.perimeter, 0.04, 1e-10);
}

TEST(PrintRegion, AreaOnATiltedPlaneIsThePlanarAreaOverTheCosine) {
  // z = 0.3 x: dA = sqrt(1 + 0.09) dx dy; edges along x stretch as much
  const TestSkin skin([](double x, double) { return 0.3 * x; }, 0.03, 0.7e-3);
  const PrintRegion r = make_region({rectangle_polygon(-0.005, -0.005, 0.005, 0.005)}, "test");
  const RegionMeasure m = measure_region(r, skin.chart, 1e-4);
  const double stretch = std::sqrt(1.09);
  EXPECT_NEAR(m.area, 1e-4 * stretch, 1e-11);
  EXPECT_NEAR(m.perimeter, 0.02 * stretch + 0.02, 1e-9);
}

TEST(PrintRegion, AHoleIsTakenOutInEitherOrientation) {
  const TestSkin skin([](double, double) { return 0.0; }, 0.03, 1e-3);
  const Eigen::Matrix2Xd hole = rectangle_polygon(-0.002, -0.002, 0.002, 0.002);
  for (const Eigen::Matrix2Xd& h : {hole, Eigen::Matrix2Xd(hole.rowwise().reverse())}) {
    const PrintRegion r = make_region({rectangle_polygon(-0.005, -0.005, 0.005, 0.005), h}, "test");
    ASSERT_EQ(r.loops.size(), 2u);
    EXPECT_GT(signed_area(r.loops[0]), 0.0);
    EXPECT_LT(signed_area(r.loops[1]), 0.0);
    EXPECT_NEAR(measure_region(r, skin.chart, 1e-4).area, 1e-4 - 1.6e-5, 1e-12);
    EXPECT_FALSE(r.contains({0.0, 0.0}));
    EXPECT_TRUE(r.contains({0.003, 0.0}));
  }
}

TEST(PrintRegion, RefusesALoopThatCrossesItselfAndHolesThatSplitIt) {
  Eigen::Matrix2Xd bow(2, 4);
  bow << 0, 0.01, 0.01, 0, 0, 0.01, 0, 0.01;
  EXPECT_NE(ppfc::test::error_of([&] { make_region({bow}, "f.csv"); }).find("crosses itself"),
            std::string::npos);
  const std::string split = ppfc::test::error_of([] {
    make_region({rectangle_polygon(0, 0, 0.01, 0.01), rectangle_polygon(0.004, -1, 0.006, 1)},
                "f.csv");
  });
  EXPECT_NE(split.find("into 2 parts"), std::string::npos) << split;
}

TEST(PrintRegion, EdgeRmsDistanceOfConcentricCircles) {
  const PrintRegion a = make_region({circle_polygon({0.001, 0.0}, 0.005, 2000)}, "a");
  const PrintRegion b = make_region({circle_polygon({0.001, 0.0}, 0.0052, 2000)}, "b");
  EXPECT_NEAR(edge_rms_distance(a, b, 1e-4), 2e-4, 1e-7);
  EXPECT_NEAR(edge_rms_distance(a, a, 1e-4), 0.0, 1e-9);
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = ppfc::test::fresh_dir("outline", name);
  const std::filesystem::path file = dir / "outline.csv";
  std::ofstream(file) << text;
  return file;
}

TEST(OutlineCsv, ReadsOneLoopAndLoopsWithHoles) {
  const PrintRegion one = read_outline_csv(
      write("one", "# drawn on the scan\nx_mm,y_mm\n0,0\n10,0\n10,10\n0,10\n0,0\n"));
  ASSERT_EQ(one.loops.size(), 1u);
  EXPECT_NEAR(polygons_area(one.loops), 1e-4, 1e-15);
  const PrintRegion two = read_outline_csv(
      write("two", "loop,x_mm,y_mm\n0,0,0\n0,0,10\n0,10,10\n0,10,0\n1,4,4\n1,6,4\n1,6,6\n1,4,6\n"));
  ASSERT_EQ(two.loops.size(), 2u);
  EXPECT_NEAR(polygons_area(two.loops), 0.96e-4, 1e-15);
}

TEST(OutlineCsv, BadFilesAreRefusedWithFileLineAndColumn) {
  struct Case {
    const char* text;
    const char* where;  // file:line:column
    const char* what;
  };
  const Case cases[] = {
      {"x,y\n0,0\n", ":1:1:", "expected the header 'x_mm,y_mm' or 'loop,x_mm,y_mm', found 'x,y'"},
      {"x_mm,y_mm\n0,0\n1,abc\n1,1\n", ":3:3:", "expected y_mm (a finite number), found 'abc'"},
      {"x_mm,y_mm\n0,0\n1, 0,2\n", ":3:6:", "expected 2 cells, found 3"},
      {"x_mm,y_mm\n0,0\n1,nan\n", ":3:3:", "found 'nan'"},
      {"x_mm,y_mm\n0,0\n1,0\n", ":2:1:", "expected a loop of at least 3 corners, found 2"},
      {"loop,x_mm,y_mm\n0,0,0\n0,1,0\n0,1,1\n2,0,0\n", ":5:1:", "expected loop 0 or 1, found '2'"},
      {"loop,x_mm,y_mm\n1,0,0\n", ":2:1:", "expected loop 0, found '1'"},
      {"x_mm,y_mm\n", ":2:1:", "expected corners, found none"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::filesystem::path file = write("bad" + std::to_string(i++), c.text);
    const std::string message = ppfc::test::error_of([&] { read_outline_csv(file); });
    EXPECT_NE(message.find(file.string() + c.where), std::string::npos) << message;
    EXPECT_NE(message.find(c.what), std::string::npos) << message;
  }
  EXPECT_NE(ppfc::test::error_of([] {
              read_outline_csv("/nonexistent/outline.csv");
            }).find("cannot read"),
            std::string::npos);
}

}  // namespace
}  // namespace ppfc::app
