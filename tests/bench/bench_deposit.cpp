// Time per call of the deposited surface on the nominal forearm: building
// the field (the skin under every node), a control step's deposit, and the
// queries a control step makes of skin plus bead (the rangefinder's ray, the
// true gap, the nozzle's contact), over a layer printed on the skin and a
// second one printed on it. Times are the thread's CPU time per call.
//
//   build/tests/bench/ppfc-bench-deposit [cell_mm]

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "deposit/deposited_surface.hpp"
#include "deposit/skin_and_bead.hpp"
#include "surface/skin.hpp"

namespace {

using namespace ppfc::app;

// the thread's CPU time (s): on a machine other jobs share, what this one spent
struct Clock {
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

double seconds_since(double start) { return Clock::now() - start; }

struct Tip {
  Eigen::Vector3d point, axis;  // rest coordinates
};

// a raster over the top of the layer below, 0.8 mm lines, the nozzle along
// the skin's inward normal `gap` over it; 0.06 mm steps (6 mm/s
// at 100 Hz)
std::vector<Tip> raster(const DepositedSurface& s, double gap) {
  const GridGeometry& g = s.grid();
  const std::vector<double> below = s.top();  // the layer below, as the rangefinder saw it
  std::vector<Tip> tips;
  for (double y = -12e-3; y <= 12e-3; y += 0.8e-3) {
    for (double x = -12e-3; x <= 12e-3; x += 0.06e-3) {
      const double h = 0.02e-3;
      const double z = interpolate(g, below, Eigen::Vector2d(x, y));
      const auto skin_z = [&](double u, double v) {
        return interpolate(g, s.skin(), Eigen::Vector2d(u, v));
      };
      const double zx = (skin_z(x + h, y) - skin_z(x - h, y)) / (2 * h);
      const double zy = (skin_z(x, y + h) - skin_z(x, y - h)) / (2 * h);
      const Eigen::Vector3d n = Eigen::Vector3d(-zx, -zy, 1.0).normalized();
      tips.push_back({g.to_rest(Eigen::Vector3d(x, y, z) + gap * n), g.frame.linear() * -n});
    }
  }
  return tips;
}

void layer(DepositedSurface& s, const SurfaceQuery& skin, int number) {
  s.begin_layer();
  const std::vector<Tip> tips = raster(s, 0.8e-3);
  const double volume = 0.64e-6 * 0.06e-3;  // A times a step's length
  auto start = Clock::now();
  s.begin_stroke();
  for (const Tip& t : tips) s.deposit(t.point, t.axis, volume);
  s.end_stroke();
  const double deposit = seconds_since(start) / tips.size();
  // the queries over the layer just laid: from 10 mm above the tip, as the
  // rangefinder looks; the tip's gap and contact
  double sink = 0.0;
  start = Clock::now();
  for (const Tip& t : tips) {
    const auto hit = s.bead_ray(t.point - 10e-3 * t.axis, t.axis, 0.05, Top::layer_below);
    if (hit) sink += hit->distance;
  }
  const double ray = seconds_since(start) / tips.size();
  start = Clock::now();
  for (const Tip& t : tips) sink += skin.ray(t.point - 10e-3 * t.axis, t.axis, 0.05)->distance;
  const double skin_ray = seconds_since(start) / tips.size();
  start = Clock::now();
  for (const Tip& t : tips) sink += skin_and_bead_gap(skin, s, Top::layer_below, t.point, t.axis);
  const double gap = seconds_since(start) / tips.size();
  start = Clock::now();
  for (const Tip& t : tips) sink += s.bead_clearance(t.point, 0.5e-3, Top::layer_below);
  const double clearance = seconds_since(start) / tips.size();
  start = Clock::now();
  for (const Tip& t : tips)
    sink += nozzle_contact(skin, s, Top::layer_below, t.point, 0.2e-3).clearance;
  const double contact = seconds_since(start) / tips.size();
  std::printf(
      "layer %d (%zu steps, %.1f mm^3): deposit %.2f us, bead_ray %.2f us (the skin's ray %.2f "
      "us), gap %.2f us, bead_clearance %.2f us, nozzle_contact %.2f us  [%g]\n",
      number, tips.size(), s.volume() * 1e9, deposit * 1e6, ray * 1e6, skin_ray * 1e6, gap * 1e6,
      clearance * 1e6, contact * 1e6, sink);
}

}  // namespace

int main(int argc, char** argv) {
  const double cell = argc > 1 ? std::atof(argv[1]) * 1e-3 : 0.1e-3;
  SkinParams section;
  const Eigen::Isometry3d pose = skin_pose(section);
  const SurfaceQuery skin(generate_skin(section, 1).transformed(pose));
  auto start = Clock::now();
  DepositConfig config;
  config.cell = cell;
  DepositedSurface s = deposited_surface_over(skin, pose, Eigen::Vector2d(-14e-3, -14e-3),
                                              Eigen::Vector2d(14e-3, 14e-3), config);
  const GridGeometry& grid = s.grid();
  std::printf("field: %d x %d nodes of %.3f mm, built in %.1f ms\n", grid.nx, grid.ny, cell * 1e3,
              seconds_since(start) * 1e3);
  layer(s, skin, 1);
  layer(s, skin, 2);
  return 0;
}
