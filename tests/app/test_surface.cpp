// Surfaces: the generated skin, mesh files and the calibration error (the
// queries: test_surface_query.cpp; the print patterns: test_path_planner.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "ppfc/error.hpp"
#include "surface/mesh_io.hpp"
#include "surface/path_planner.hpp"
#include "surface/patterns.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"
#include "surface/triangle.hpp"
#include "temp_files.hpp"
#include "test_support.hpp"

namespace ppfc::app {
namespace {

using ppfc::test::near_relative;
using ppfc::test::uniform;

std::string temp_file(const std::string& name) { return test::temp_file("surface", name); }

void write_bytes(const std::string& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

using ppfc::test::error_of;

SkinParams coarse_skin(double resolution_mm = 2.0) {
  SkinParams skin;
  skin.resolution_mm = resolution_mm;
  return skin;
}

Eigen::Vector3d mesh_centroid(const TriangleMesh& m, int f) {
  return (m.vertices.col(m.faces(0, f)) + m.vertices.col(m.faces(1, f)) +
          m.vertices.col(m.faces(2, f))) /
         3.0;
}

// ---------------------------------------------------------------- skin

TEST(Skin, SameSeedSameMeshBitForBitOtherSeedDiffers) {
  const TriangleMesh a = generate_skin(coarse_skin(), 7), b = generate_skin(coarse_skin(), 7);
  const TriangleMesh c = generate_skin(coarse_skin(), 8);
  ASSERT_EQ(a.vertices.cols(), b.vertices.cols());
  EXPECT_EQ(0,
            std::memcmp(a.vertices.data(), b.vertices.data(), sizeof(double) * a.vertices.size()));
  EXPECT_EQ(0, std::memcmp(a.normals.data(), b.normals.data(), sizeof(double) * a.normals.size()));
  EXPECT_TRUE(a.faces == b.faces);
  ASSERT_EQ(a.vertices.cols(), c.vertices.cols());
  EXPECT_GT((a.vertices - c.vertices).cwiseAbs().maxCoeff(), 1e-4);  // bumps moved (m)
}

TEST(Skin, UnitIntervalIsPortableAndInRange) {
  std::mt19937_64 engine(1);
  // the standard fixes mt19937_64's output, so the first draw is known
  std::mt19937_64 reference(1);
  EXPECT_EQ(unit_interval(engine), static_cast<double>(reference() >> 11) / 9007199254740992.0);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = unit_interval(engine);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Skin, NormalsAreUnitAndOutward) {
  const SkinParams skin = coarse_skin();
  const TriangleMesh m = generate_skin(skin, 3);
  for (int v = 0; v < m.vertex_count(); ++v) ASSERT_NEAR(m.normals.col(v).norm(), 1.0, 1e-12) << v;
  // each face points away from a point inside the body, and so do its vertex normals
  const double inside_z = 1e-3 * skin.semi_axis_z_mm / 4.0;
  for (int f = 0; f < m.face_count(); ++f) {
    const Eigen::Vector3d c = mesh_centroid(m, f);
    const Eigen::Vector3d n = m.face_cross(f).normalized();
    ASSERT_GT(n.dot(c - Eigen::Vector3d(0.5 * c.x(), 0.0, inside_z)), 0.0) << "face " << f;
    for (int j = 0; j < 3; ++j) ASSERT_GT(n.dot(m.normals.col(m.faces(j, f))), 0.0) << "face " << f;
  }
  // the top of the arm faces up
  EXPECT_GT(m.normals.col(m.faces(0, 0)).norm(), 0.0);
  const SkinShape shape(skin, 3);
  EXPECT_GT(shape.normal(0.0, M_PI / 2).z(), 0.95);
}

TEST(Skin, AnalyticNormalsMatchCentralDifferences) {
  const SkinParams skin;  // 6 bumps and the wound
  const unsigned seed = 11;
  const SkinShape shape(skin, seed);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 500; ++trial) {
    const double x = uniform(rng, -60.0, 60.0), theta = uniform(rng, 0.05, M_PI - 0.05);
    const double hx = std::sqrt(1e-16) * std::max(1.0, std::abs(x)) * 1e2;
    const double ht = std::sqrt(1e-16) * 1e2;
    const Eigen::Vector3d s_x =
        (shape.point(x + hx, theta) - shape.point(x - hx, theta)) / (2 * hx);
    const Eigen::Vector3d s_t =
        (shape.point(x, theta + ht) - shape.point(x, theta - ht)) / (2 * ht);
    const Eigen::Vector3d numeric = s_t.cross(s_x).normalized();
    ASSERT_TRUE(near_relative(shape.normal(x, theta), numeric, 1e-6, 1e-7,
                              "normal at x " + std::to_string(x) + " theta " +
                                  std::to_string(theta) + " seed " + std::to_string(seed)));
    // the height gradient itself
    const double y = skin.semi_axis_y_mm * std::cos(theta);
    const Eigen::Vector2d g(
        (shape.displacement(x + hx, y) - shape.displacement(x - hx, y)) / (2 * hx),
        (shape.displacement(x, y + hx) - shape.displacement(x, y - hx)) / (2 * hx));
    ASSERT_TRUE(near_relative(shape.displacement_gradient(x, y), g, 1e-6, 1e-8, "gradient"));
  }
}

TEST(Skin, AnalyticVertexNormalsAgreeWithTheTriangles) {
  const TriangleMesh m = generate_skin(coarse_skin(1.0), 5);
  const Eigen::Matrix3Xd averaged = vertex_normals(m.vertices, m.faces);
  double worst = 0.0;
  for (int v = 0; v < m.vertex_count(); ++v) {
    // shell vertices away from the sharp rim
    if (m.vertices(2, v) < 5e-3 || std::abs(m.vertices(0, v)) > 0.055) continue;
    worst = std::max(worst, std::acos(std::min(1.0, averaged.col(v).dot(m.normals.col(v)))));
  }
  EXPECT_LT(worst * 180.0 / M_PI, 1.0);
}

TEST(Skin, ClosedBodyEnclosesTheHalfCylinder) {
  SkinParams skin = coarse_skin(1.0);
  skin.bumps = 0;
  skin.wound_depth_mm = 0.0;
  const TriangleMesh m = generate_skin(skin, 1);
  // divergence theorem: the outward-oriented closed surface gives the volume
  double volume = 0.0;
  for (int f = 0; f < m.face_count(); ++f) {
    volume += m.vertices.col(m.faces(0, f))
                  .dot(m.vertices.col(m.faces(1, f)).cross(m.vertices.col(m.faces(2, f)))) /
              6.0;
  }
  const double expected =
      M_PI * skin.semi_axis_y_mm * skin.semi_axis_z_mm / 2.0 * skin.length_mm * 1e-9;
  EXPECT_NEAR(volume / expected, 1.0, 1e-3);
  // top at z = semi_axis_z
  EXPECT_NEAR(m.vertices.row(2).maxCoeff(), skin.semi_axis_z_mm * 1e-3, 1e-12);
}

TEST(Skin, RejectsBadDimensions) {
  SkinParams skin;
  skin.length_mm = -1.0;
  EXPECT_NE(error_of([&] { generate_skin(skin, 1); }).find("length_mm"), std::string::npos);
  skin = SkinParams();
  skin.resolution_mm = std::nan("");
  EXPECT_NE(error_of([&] { generate_skin(skin, 1); }).find("resolution_mm"), std::string::npos);
}

// ---------------------------------------------------------------- mesh files

TEST(MeshIo, BinaryStlRoundTrip) {
  const TriangleMesh m = generate_skin(coarse_skin(4.0), 2);
  const std::string file = temp_file("round_trip.stl");
  write_binary_stl(m, file);
  const TriangleMesh loaded = load_mesh(file, 1.0);
  // same triangles, corner by corner, to float precision
  ASSERT_EQ(loaded.face_count(), m.face_count());
  for (int f = 0; f < m.face_count(); ++f) {
    for (int j = 0; j < 3; ++j) {
      ASSERT_LT((loaded.vertices.col(loaded.faces(j, f)) - m.vertices.col(m.faces(j, f))).norm(),
                1e-7)
          << "face " << f;
    }
  }
  // duplicated rim vertices merge: fewer vertices, no fewer positions
  EXPECT_LT(loaded.vertex_count(), m.vertex_count());
  EXPECT_NEAR(loaded.area(), m.area(), 1e-6 * m.area());
  // a scale of 1000 (millimetre files)
  EXPECT_NEAR(load_mesh(file, 1000.0).area(), 1e6 * m.area(), 1e-6 * 1e6 * m.area());
}

TEST(MeshIo, ObjRoundTripIsExact) {
  const TriangleMesh m = generate_skin(coarse_skin(4.0), 2);
  const std::string file = temp_file("round_trip.obj");
  write_obj(m, file);
  const TriangleMesh loaded = load_mesh(file, 1.0);
  EXPECT_TRUE(loaded.vertices == m.vertices);
  EXPECT_TRUE(loaded.faces == m.faces);
  // normals are recomputed from the faces
  EXPECT_TRUE(
      near_relative(loaded.normals, vertex_normals(m.vertices, m.faces), 0.0, 1e-12, "normals"));
}

TEST(MeshIo, AsciiStlMergesVerticesAndFollowsFacetNormals) {
  const std::string file = temp_file("square.stl");
  // two triangles of the unit square, the second wound clockwise but with a +z facet normal
  write_bytes(file,
              "solid square\n"
              "  facet normal 0 0 1\n    outer loop\n"
              "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 1 1 0\n"
              "    endloop\n  endfacet\n"
              "  FACET NORMAL 0 0 1\r\n    outer loop\n"
              "      vertex 0 0 0\n      vertex 0 1.0000000001 0\n      vertex 1 1 0\n"
              "    endloop\n  endfacet\n"
              "endsolid square\n");
  const TriangleMesh m = load_mesh(file, 1.0);
  EXPECT_EQ(m.vertex_count(), 4);
  EXPECT_EQ(m.face_count(), 2);
  for (int f = 0; f < 2; ++f) EXPECT_GT(m.face_cross(f).z(), 0.0);
  for (int v = 0; v < 4; ++v) EXPECT_NEAR(m.normals(2, v), 1.0, 1e-12);
  EXPECT_NEAR(m.area(), 1.0, 1e-9);
}

TEST(MeshIo, ObjFansPolygonsAndResolvesNegativeIndices) {
  const std::string file = temp_file("polygons.obj");
  write_bytes(file,
              "# a unit square as a quad, and a triangle by relative indices\n"
              "o square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
              "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
              "v 0 0 1\nv 1 0 1\nv 0 1 1 # trailing comment\n"
              "f -3//1 -2//1 -1//1\n");
  const TriangleMesh m = load_mesh(file, 2.0);
  EXPECT_EQ(m.vertex_count(), 7);
  EXPECT_EQ(m.face_count(), 3);
  EXPECT_NEAR(m.area(), 4.0 * 1.5, 1e-12);  // scale 2
  EXPECT_TRUE((m.faces.col(2).array() == Eigen::Array3i(4, 5, 6)).all());
}

TEST(MeshIo, MalformedFilesNameTheFileAndLine) {
  const auto message = [](const std::string& name, const std::string& contents) {
    const std::string file = temp_file(name);
    write_bytes(file, contents);
    return std::make_pair(file, error_of([&] { load_mesh(file, 1.0); }));
  };
  const auto contains = [](const std::pair<std::string, std::string>& r, const std::string& what) {
    return r.second.find(r.first) != std::string::npos && r.second.find(what) != std::string::npos;
  };
  std::string stl = to_binary_stl(generate_skin(coarse_skin(8.0), 1));
  EXPECT_TRUE(contains(message("empty.stl", ""), "empty")) << message("empty.stl", "").second;
  EXPECT_TRUE(contains(message("empty.obj", ""), "empty"));
  const auto truncated = message("truncated.stl", stl.substr(0, stl.size() - 7));
  EXPECT_TRUE(contains(truncated, "truncated")) << truncated.second;
  const auto bad_index = message("bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  EXPECT_TRUE(contains(bad_index, ":4:") && contains(bad_index, "9")) << bad_index.second;
  const auto zero_index = message("zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_TRUE(contains(zero_index, ":4:")) << zero_index.second;
  const auto bad_number =
      message("bad_number.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n");
  EXPECT_TRUE(contains(bad_number, ":4:") && contains(bad_number, "zero")) << bad_number.second;
  const auto cut_ascii =
      message("cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n");
  EXPECT_TRUE(contains(cut_ascii, "end of file")) << cut_ascii.second;
  const auto flat = message("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_TRUE(contains(flat, "degenerate")) << flat.second;
  const auto no_faces = message("no_faces.obj", "v 0 0 0\n");
  EXPECT_TRUE(contains(no_faces, "no faces")) << no_faces.second;
  const auto nan_vertex = message("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_TRUE(contains(nan_vertex, "non-finite")) << nan_vertex.second;
  EXPECT_NE(error_of([] { load_mesh(temp_file("missing.stl"), 1.0); }).find("missing.stl"),
            std::string::npos);
  EXPECT_NE(error_of([] { load_mesh(temp_file("mesh.ply"), 1.0); }).find(".ply"),
            std::string::npos);
}

TEST(MeshValidation, NamesWhatIsWrong) {
  TriangleMesh m = generate_skin(coarse_skin(8.0), 1);
  EXPECT_EQ(error_of([&] { validate_mesh(m, "skin"); }), "");
  TriangleMesh bad = m;
  bad.faces(1, 3) = m.vertex_count();
  EXPECT_NE(
      error_of([&] { validate_mesh(bad, "skin.obj"); }).find("skin.obj: invalid mesh: triangle 3"),
      std::string::npos);
  bad = m;
  bad.vertices(0, 5) = std::nan("");
  EXPECT_NE(error_of([&] { validate_mesh(bad, "skin"); }).find("vertex 5"), std::string::npos);
  EXPECT_NE(error_of([&] { validate_mesh(TriangleMesh(), "nothing"); }).find("no vertices"),
            std::string::npos);
}

// ---------------------------------------------------------------- poses

TEST(Poses, SkinPoseAndCalibrationConventions) {
  SkinParams skin;
  skin.position_mm = {450.0, 10.0, 150.0};
  skin.orientation_deg = {0.0, 0.0, 90.0};
  const Eigen::Isometry3d pose = skin_pose(skin);
  EXPECT_TRUE(near_relative(pose.translation(), Eigen::Vector3d(0.45, 0.01, 0.15), 0.0, 1e-15));
  EXPECT_TRUE(near_relative(pose.linear() * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), 0.0,
                            1e-15));
  // z y x: Rz * Ry * Rx
  const Eigen::Matrix3d r = rotation_zyx_deg({10.0, 20.0, 30.0});
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(M_PI / 9, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(M_PI / 18, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_TRUE(near_relative(r, expected, 0.0, 1e-15));
}

TEST(Poses, CalibrationRotationKeepsThePivotFixed) {
  const Eigen::Vector3d pivot(0.45, 0.02, 0.185);
  CalibrationErrorParams rotation_only;
  rotation_only.translation_mm = {0.0, 0.0, 0.0};
  rotation_only.rotation_deg = {3.0, -2.0, 5.0};
  const Eigen::Isometry3d t = calibration_error(rotation_only, pivot);
  EXPECT_LT((t * pivot - pivot).norm(), 1e-15);
  EXPECT_TRUE(near_relative(t.linear(), rotation_zyx_deg(rotation_only.rotation_deg), 0.0, 1e-15));
  // the nominal error moves the pivot by its translation only
  const CalibrationErrorParams nominal;
  const Eigen::Vector3d moved = calibration_error(nominal, pivot) * pivot - pivot;
  EXPECT_TRUE(near_relative(moved, Eigen::Vector3d(0.3e-3, 0.2e-3, -1.97e-3), 0.0, 1e-15));
}

}  // namespace
}  // namespace ppfc::app
