// A print in pieces in closed loop (run/print_sequence.hpp) with PPFC+ and
// no calibration error, checked by computations of this file's own: the
// shipped slicer's G-code printed on the forearm against its extruding moves
// parsed here and wrapped down the skin frame's z onto the exact skin by a
// ray each, and the U outline printed in pieces with no bead between them
// (every deposit point inside the outline drawn in its CSV, as far out as
// half a bead).

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run/runner.hpp"
#include "run/world.hpp"
#include "scenario/scenario_loader.hpp"
#include "surface/skin.hpp"

namespace ppfc::app {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(PPFC_SOURCE_DIR) + "/scenarios/";
const std::vector<std::string> kNoCalibration = {"calibration.translation_mm=[0, 0, 0]",
                                                 "calibration.rotation_deg=[0, 0, 0]"};

RunResult run_in(const Scenario& s, const std::string& name, fs::path& dir) {
  dir = fs::path(::testing::TempDir()) / ("ppfc_pieces_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return run_world(build_world(s), {dir.string(), true, false, {}});
}

// a CSV's numeric columns by header name, read here
std::map<std::string, std::vector<double>> read_columns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  EXPECT_FALSE(line.empty()) << file << ": no header";
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < names.size() && std::getline(cells, cell, ','); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      out[names[c]].push_back(end != cell.c_str() ? v : std::nan(""));
    }
  }
  return out;
}

// the deposit points in the skin frame (deposit.csv: the skin at rest)
std::vector<Eigen::Vector3d> deposit_in_skin_frame(const fs::path& dir,
                                                   const Eigen::Isometry3d& frame) {
  auto d = read_columns(dir / "deposit.csv");
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < d["x"].size(); ++i) {
    out.push_back(frame.inverse() * Eigen::Vector3d(d["x"][i], d["y"][i], d["z"][i]));
  }
  return out;
}

double segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
  return (a + u * ab - p).norm();
}

// the extruding moves of the G-code's layer (after ;LAYER:0), skin frame
// x-y (m), each a segment: G0/G1 in absolute positions (G90) with absolute
// (M82) or relative (M83) E, G92 resetting E; E rising is extruding
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> extruding_moves(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  Eigen::Vector2d at(0, 0);
  double e = 0.0;
  bool relative_e = false, layer = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(";LAYER:", 0) == 0) layer = true;
    line = line.substr(0, line.find(';'));
    std::stringstream words(line);
    std::string code;
    words >> code;
    if (code == "M82") relative_e = false;
    if (code == "M83") relative_e = true;
    if (code != "G0" && code != "G1" && code != "G92") continue;
    Eigen::Vector2d to = at;
    double e_to = e;
    bool has_e = false;
    for (std::string w; words >> w;) {
      const double v = std::stod(w.substr(1));
      if (w[0] == 'X') to.x() = v * 1e-3;
      if (w[0] == 'Y') to.y() = v * 1e-3;
      if (w[0] == 'E') {
        has_e = true;
        e_to = code == "G92" || !relative_e ? v : e + v;
      }
    }
    if (code == "G92") {
      if (has_e) e = e_to;
      continue;
    }
    if (layer && has_e && e_to > e + 1e-9 && (to - at).norm() > 0) out.emplace_back(at, to);
    at = to;
    e = e_to;
  }
  return out;
}

// the moves wrapped onto the skin: sampled every 0.05 mm, each sample moved
// down the skin frame's z onto the exact skin (skin frame, m)
std::vector<std::vector<Eigen::Vector3d>> wrapped(
    const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& moves, const World& w,
    const Eigen::Isometry3d& frame) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  const Eigen::Vector3d down = -frame.linear().col(2);
  for (const auto& [a, b] : moves) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05e-3)));
    out.emplace_back();
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d xy = a + (b - a) * (static_cast<double>(i) / n);
      const Eigen::Vector3d above = frame * Eigen::Vector3d(xy.x(), xy.y(), 0.05);
      const auto hit = w.truth->ray(above, down, 0.2);
      EXPECT_TRUE(hit.has_value()) << "no skin under " << xy.transpose();
      if (hit) out.back().push_back(frame.inverse() * hit->point);
    }
  }
  return out;
}

TEST(PrintPieces, TheShippedGcodeIsPrintedAlongItsExtrudingMovesWrappedOnTheSkin) {
  const Scenario s =
      compose_scenario(kScenarios + "gcode.yaml", {kScenarios + "tuned/plus.yaml"}, kNoCalibration);
  fs::path dir;
  const RunResult r = run_in(s, "gcode", dir);
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.metrics.nozzle_contacts, 0);
  const Eigen::Isometry3d frame = skin_pose(s.skin);
  const auto moves = extruding_moves(s.path.gcode_file);
  ASSERT_GT(moves.size(), 100u);
  const auto lines = wrapped(moves, build_world(s), frame);
  const std::vector<Eigen::Vector3d> deposit = deposit_in_skin_frame(dir, frame);
  ASSERT_GT(deposit.size(), 1000u);
  // each deposit point against the nearest wrapped extruding move
  double sum2 = 0.0, worst = 0.0;
  for (const Eigen::Vector3d& p : deposit) {
    double best = INFINITY;
    for (const auto& line : lines) {
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        best = std::min(best, segment_distance(line[i], line[i + 1], p));
      }
    }
    sum2 += best * best;
    worst = std::max(worst, best);
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(deposit.size()));
  EXPECT_LT(rms, 0.05e-3) << "deposit against the wrapped G-code, rms";
  EXPECT_LT(worst, 0.2e-3) << "and at worst (a bead laid on a travel move would be farther)";
  // and every extruding move printed: each sample has a deposit point near
  int bare = 0, samples = 0;
  for (const auto& line : lines) {
    for (const Eigen::Vector3d& q : line) {
      ++samples;
      double best = INFINITY;
      for (const Eigen::Vector3d& p : deposit) best = std::min(best, (p - q).norm());
      bare += best > 0.15e-3 ? 1 : 0;
    }
  }
  EXPECT_LT(bare, samples / 200) << bare << " of " << samples << " samples without bead";
  std::printf("G-code on the skin: deposit rms %.4f mm, max %.4f mm; %d of %d samples bare\n",
              rms * 1e3, worst * 1e3, bare, samples);
}

// the planar distance from p to a closed polygon, negative inside
double signed_distance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = INFINITY;
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d a = poly[j], b = poly[i];
    if ((b.y() > p.y()) != (a.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
    const Eigen::Vector2d ab = b - a;
    const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + u * ab - p).norm());
  }
  return inside ? -best : best;
}

TEST(PrintPieces, TheUOutlinePrintsInPiecesWithNoBeadBetweenThem) {
  const Scenario s = compose_scenario(kScenarios + "outline.yaml", {kScenarios + "tuned/plus.yaml"},
                                      kNoCalibration);
  fs::path dir;
  const RunResult r = run_in(s, "outline", dir);
  EXPECT_EQ(r.metrics.outcome, Outcome::completed);
  EXPECT_EQ(r.metrics.nozzle_contacts, 0);
  EXPECT_GE(r.metrics.pieces, 2);
  EXPECT_GE(r.metrics.region_coverage, 0.98);
  EXPECT_GT(r.metrics.travel_mm, 2 * s.path.travel_clearance_mm * (r.metrics.pieces - 1));
  auto outline = read_columns(s.path.outline_file);
  std::vector<Eigen::Vector2d> poly;
  for (std::size_t i = 0; i < outline["x_mm"].size(); ++i) {
    poly.emplace_back(outline["x_mm"][i] * 1e-3, outline["y_mm"][i] * 1e-3);
  }
  ASSERT_GT(poly.size(), 8u);
  // no bead centre outside the outline (the outermost line lies half a bead
  // inside it; a bead laid while crossing the notch would lie outside)
  int outside = 0;
  const auto deposit = deposit_in_skin_frame(dir, skin_pose(s.skin));
  ASSERT_GT(deposit.size(), 1000u);
  for (const Eigen::Vector3d& p : deposit)
    outside += signed_distance(poly, p.head<2>()) > 0 ? 1 : 0;
  EXPECT_EQ(outside, 0) << "deposit points outside the outline";
  // the trace: every travel row is not extruding, and there are travel rows
  std::ifstream trace(dir / "trace.csv");
  std::string line;
  std::getline(trace, line);
  int travel = 0, travel_extruding = 0;
  while (std::getline(trace, line)) {
    const std::string status = line.substr(line.rfind(',') + 1);
    if (status.rfind("travel", 0) != 0) continue;
    ++travel;
    // extruding is the third column from the end (extruding, solve_us, status)
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    travel_extruding += cells[cells.size() - 3] != "0" ? 1 : 0;
  }
  EXPECT_GT(travel, 0);
  EXPECT_EQ(travel_extruding, 0);
}

}  // namespace
}  // namespace ppfc::app
