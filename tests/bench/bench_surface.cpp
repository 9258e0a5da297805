// Time per SurfaceQuery::ray and SurfaceQuery::closest call on the nominal
// skin (1 mm) and a finer one (about 100k+ triangles), and per plan_path.

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "surface/path_planner.hpp"
#include "surface/skin.hpp"
#include "surface/surface_query.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void bench(double resolution_mm) {
  using namespace ppfc::app;
  SkinParams skin;
  skin.resolution_mm = resolution_mm;
  const Eigen::Isometry3d pose = skin_pose(skin);
  auto start = Clock::now();
  const TriangleMesh mesh = generate_skin(skin, 1).transformed(pose);
  const double generate = seconds_since(start);
  start = Clock::now();
  const SurfaceQuery query(mesh);
  const double build = seconds_since(start);

  // rays from 5 cm above the top down onto it, and points within 5 mm of it
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-0.05, 0.05), y(-0.03, 0.03), off(-0.005, 0.005);
  const int n = 200000;
  std::vector<Eigen::Vector3d> origins(n), points(n);
  for (int i = 0; i < n; ++i) {
    origins[i] = pose * Eigen::Vector3d(x(rng), y(rng), 0.08);
    points[i] = mesh.vertices.col(rng() % mesh.vertex_count()) +
                Eigen::Vector3d(off(rng), off(rng), off(rng));
  }
  const Eigen::Vector3d down = -pose.linear().col(2);
  double sink = 0.0;
  int hits = 0;
  start = Clock::now();
  for (const Eigen::Vector3d& o : origins) {
    const auto hit = query.ray(o, down, 1.0);
    if (hit) {
      ++hits;
      sink += hit->distance;
    }
  }
  const double ray = seconds_since(start) / n;
  start = Clock::now();
  for (const Eigen::Vector3d& p : points) sink += query.closest(p).distance;
  const double closest = seconds_since(start) / n;
  // closer to the surface: along the outward normal, up to 1 mm
  for (int i = 0; i < n; ++i) {
    const int v = static_cast<int>(rng() % mesh.vertex_count());
    points[i] = mesh.vertices.col(v) + 0.2 * off(rng) * mesh.normals.col(v);
  }
  start = Clock::now();
  for (const Eigen::Vector3d& p : points) sink += query.closest(p).distance;
  const double closest_near = seconds_since(start) / n;
  start = Clock::now();
  const PlannedPath path = plan_path(PathPatternParams(), query, pose);
  const double plan = seconds_since(start);
  // coherent queries, as a rangefinder and the metrics make them: along the
  // path, 1 mm above it, looking down the tool axis
  const int laps = 100;
  start = Clock::now();
  for (int lap = 0; lap < laps; ++lap) {
    for (Eigen::Index k = 0; k < path.points.cols(); ++k) {
      const Eigen::Vector3d above = path.points.col(k) - 1e-3 * path.normals.col(k);
      sink += query.closest(above).distance;
    }
  }
  const double closest_path = seconds_since(start) / (laps * path.points.cols());
  start = Clock::now();
  for (int lap = 0; lap < laps; ++lap) {
    for (Eigen::Index k = 0; k < path.points.cols(); ++k) {
      const Eigen::Vector3d above = path.points.col(k) - 1e-3 * path.normals.col(k);
      const auto hit = query.ray(above, path.normals.col(k), 0.05);
      sink += hit ? hit->distance : 0.0;
    }
  }
  const double ray_path = seconds_since(start) / (laps * path.points.cols());
  std::printf("resolution %.2f mm, along the path 1 mm above it: ray %.2f us, closest %.2f us\n",
              resolution_mm, 1e6 * ray_path, 1e6 * closest_path);
  std::printf(
      "resolution %.2f mm: %d triangles (generate %.1f ms, build %.1f ms, depth %d), ray %.2f us "
      "(%d/%d hit), closest %.2f us (within 5 mm), %.2f us (within 1 mm), plan_path %.1f ms for %d "
      "points [%g]\n",
      resolution_mm, mesh.face_count(), 1e3 * generate, 1e3 * build, query.depth(), 1e6 * ray, hits,
      n, 1e6 * closest, 1e6 * closest_near, 1e3 * plan, static_cast<int>(path.points.cols()),
      sink > 0 ? 1.0 : 0.0);
}

}  // namespace

int main() {
  bench(1.0);
  bench(0.5);
  bench(0.25);
  return 0;
}
