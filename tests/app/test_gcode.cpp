// The G-code reader against hand-written files: each command kind, arcs
// against their analytic points, machine commands skipped and counted, the
// preamble, malformed files refused with their line; the shipped slicer's
// file as it comes; and a program placed on the skin.

#include <gtest/gtest.h>

#include <cmath>

#include "temp_files.hpp"
#include "toolpath/gcode.hpp"
#include "toolpath/gcode_place.hpp"
#include "toolpath_test_support.hpp"

namespace ppfc::app {
namespace {

TEST(Gcode, MovesWithAbsoluteAndRelativeEAndPositions) {
  const GcodeProgram p = parse_gcode(
      "G21\nG90\nM82\nG1 X1 Y0 F600\n"  // travel
      "G1 X2 Y0 E1\n"                   // extrudes
      "G1 X3 Y0 E1\n"                   // E stays: travel
      "M83\nG1 X4 E0.5\n"               // relative E
      "G91\nG1 X1 Y1 E0.2\n"            // relative XY (and E)
      "G90\nG92 X0 Y0\nG1 X1 Y0 E9\n"   // G92 moves the origin; E absolute again
      "G20\nG1 X1 Y1 E10\n",            // inches
      "t.gcode");
  ASSERT_EQ(p.moves.size(), 7u);
  const double mm = 1e-3;
  EXPECT_FALSE(p.moves[0].extruding);
  EXPECT_NEAR(p.moves[0].feed, 0.01, 1e-12);  // 600 mm/min
  EXPECT_TRUE(p.moves[1].extruding);
  EXPECT_FALSE(p.moves[2].extruding);
  EXPECT_TRUE(p.moves[3].extruding);
  EXPECT_TRUE(p.moves[4].extruding);
  EXPECT_NEAR((p.moves[4].to - Eigen::Vector3d(5, 1, 0) * mm).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.moves[5].to - Eigen::Vector3d(6, 1, 0) * mm).norm(), 0.0, 1e-12);
  EXPECT_TRUE(p.moves[5].extruding);  // E 9 after 1.7 (absolute, as G90 sets it)
  EXPECT_NEAR((p.moves[6].to - Eigen::Vector3d(5 + 25.4, 1 + 25.4, 0) * mm).norm(), 0.0, 1e-12);
}

TEST(Gcode, ArcsLieOnTheirCircle) {
  // a quarter counter-clockwise about (0, 0) from (5, 0) to (0, 5); a full
  // clockwise circle about (2, 0) from (0, 0); R form
  const GcodeProgram p = parse_gcode(
      "G1 X5 Y0\nG3 X0 Y5 I-5 J0 E1\nG1 X0 Y0\nG2 X0 Y0 I2 J0 E2\nG1 X10 Y0\nG2 X20 Y0 R5 E3\n",
      "arc.gcode", {1e-6});
  double quarter = 0.0, full = 0.0;
  int quarter_n = 0, full_n = 0;
  for (const GcodeMove& m : p.moves) {
    const Eigen::Vector2d q = 1e3 * m.to.head<2>();
    if (m.line == 2) {
      quarter = std::max(quarter, std::abs(q.norm() - 5.0));
      ++quarter_n;
      EXPECT_GE(q.x(), -1e-9);
      EXPECT_GE(q.y(), -1e-9);
    }
    if (m.line == 4) {
      full = std::max(full, std::abs((q - Eigen::Vector2d(2, 0)).norm() - 2.0));
      // clockwise from the circle's leftmost point: up first
      if (++full_n == 1) {
        EXPECT_GT(q.y(), 0.0);
      }
    }
    if (m.line == 6) {
      EXPECT_LT(std::abs((q - Eigen::Vector2d(15, 0)).norm() - 5.0), 1e-9);
    }
  }
  EXPECT_LT(quarter, 1e-9);
  EXPECT_LT(full, 1e-9);
  // chords: sag r (1 - cos(step / 2)) within the tolerance of 1 um
  EXPECT_GE(quarter_n, static_cast<int>(std::ceil(0.5 * M_PI / (2 * std::acos(1 - 1e-3 / 5)))));
  EXPECT_GT(full_n, 2 * quarter_n / 3);
  EXPECT_NEAR(1e3 * p.moves.back().to.x(), 20.0, 1e-9);
}

TEST(Gcode, MachineCommandsAreSkippedAndCountedAndThePreambleFound) {
  const GcodeProgram p = parse_gcode(
      "M140 S60\nM105\nM190 S60\nM104 S215\nM109 S215\nM82\nG28\nG92 E0\n"
      "G1 X0 Y20 Z0.3 F5000\nG1 X0 Y100 E15 ; the prime line\n"
      ";LAYER:0\nM107\nM106 S255\nG0 X10 Y10 Z0.2\nG1 X20 Y10 E16\nG1 X20 Y20 E17\n"
      "M84\nM104 S0\n",
      "slicer.gcode");
  EXPECT_EQ(p.skipped.at("M104"), 2);
  EXPECT_EQ(p.skipped.at("M140"), 1);
  EXPECT_EQ(p.skipped.at("G28"), 1);
  EXPECT_EQ(p.skipped_total(), 10);
  EXPECT_EQ(p.layers, 1);
  EXPECT_EQ(p.layer_lines.at(0), 11);
  EXPECT_EQ(p.preamble_moves, 2);
  EXPECT_EQ(p.moves[1].layer, -1);
  EXPECT_TRUE(p.moves[1].extruding);  // the prime extrudes, in the preamble
  EXPECT_EQ(p.moves.back().layer, 0);
}

TEST(Gcode, MalformedFilesAreRefusedWithTheirLine) {
  struct Case {
    const char* text;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"G1 X1\nG1 X1.2.3 Y0\n", "bad.gcode:2:4:", "expected a number after 'X', found 'X1.2.3'"},
      {"G1 X1\n\nG1 X0 Y{machine_depth}\n", "bad.gcode:3:7:", "found 'Y{machine_depth}'"},
      {"G5 I1 J1 P1 Q1 X2 Y2\n", "bad.gcode:1:1:", "found G5, which would change the path"},
      {"G18\n", "bad.gcode:1:1:", "found G18"},
      {"G1 X1 G1 X2\n", "bad.gcode:1:7:", "expected one command a line"},
      {"X1 Y2\n", "bad.gcode:1:1:", "found parameters alone"},
      {"G1 X0 Y0\nG2 X10 Y0 I1 J0\n", "bad.gcode:2:1:", "end lies on its circle"},
  };
  for (const Case& c : cases) {
    const std::string m = ppfc::test::error_of([&] { parse_gcode(c.text, "bad.gcode"); });
    EXPECT_NE(m.find(c.where), std::string::npos) << m;
    EXPECT_NE(m.find(c.what), std::string::npos) << m;
  }
}

TEST(Gcode, TheShippedSlicerFileRunsAsItComes) {
  const GcodeProgram p =
      read_gcode(std::string(PPFC_SOURCE_DIR) + "/scenarios/gcode/wound_disk.gcode");
  EXPECT_EQ(p.layers, 1);
  EXPECT_GT(p.preamble_moves, 3);
  // as grep counts them: G28 x2, M104 x3, M105 x2, M107, M109, M140 x3, M190, M84
  EXPECT_EQ(p.skipped_total(), 14);
  EXPECT_EQ(p.skipped.at("M104"), 3);
  EXPECT_EQ(p.skipped.at("G28"), 2);
  // every extruding move of the layer within the 20 mm disk
  int extruding = 0;
  for (const GcodeMove& m : p.moves) {
    if (m.layer != 0 || !m.extruding) continue;
    ++extruding;
    EXPECT_LE(1e3 * m.to.head<2>().norm(), 10.0 + 1e-6);
  }
  EXPECT_GT(extruding, 100);
}

TEST(Gcode, PlacedOnTheSkinAndMoreLayersRefused) {
  const ppfc::test::TestSkin skin([](double x, double y) { return 0.1 * x + 0.3 * y * y / 0.02; },
                                  0.03, 0.5e-3);
  const GcodeProgram p = parse_gcode(
      ";LAYER:0\nG0 X0 Y0 Z0.2\nG1 X5 Y0 E1\nG1 X5 Y5 E2\nG0 X-5 Y-5\nG1 X-5 Y0 E3\n", "two.gcode");
  GcodePlacement place;
  place.origin = Eigen::Vector2d(0.002, -0.001);
  const Toolpath path = place_gcode(p, skin.chart, place);
  ASSERT_EQ(path.pieces.size(), 2u);
  ASSERT_EQ(path.travel.size(), 1u);
  const ToolpathPiece& first = path.pieces[0];
  // its start over origin + (0, 0), its end over origin + (5, 5) mm, on the skin
  EXPECT_NEAR((first.points.col(0).head<2>() - place.origin).norm(), 0.0, 1e-9);
  const Eigen::Vector2d end = first.points.rightCols<1>().head<2>();
  EXPECT_NEAR((end - place.origin - Eigen::Vector2d(0.005, 0.005)).norm(), 0.0, 1e-9);
  for (Eigen::Index k = 0; k < first.points.cols(); ++k) {
    const Eigen::Vector3d q = skin.chart.at(first.points.col(k).head<2>())->point;
    EXPECT_NEAR((q - first.points.col(k)).norm(), 0.0, 1e-12);
  }
  const std::string m = ppfc::test::error_of([&] {
    place_gcode(parse_gcode(";LAYER:0\nG1 X1 Y0 E1\n;LAYER:1\nG1 X1 Y1 E2\n", "l.gcode"),
                skin.chart, place);
  });
  EXPECT_NE(m.find("l.gcode:3:1: layer 1 starts here"), std::string::npos) << m;
}

}  // namespace
}  // namespace ppfc::app
