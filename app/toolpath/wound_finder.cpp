#include "toolpath/wound_finder.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "ppfc/error.hpp"
#include "toolpath/grid_contour.hpp"

namespace ppfc::app {
namespace {

constexpr int kMaxNodes = 1'000'000;

// whole grid steps in a length: ceil and floor that a quotient's rounding
// (0.02 / 0.001 = 20.000000000000004) does not move by one
int steps_up(double length, double spacing) {
  return static_cast<int>(std::ceil(length / spacing - 1e-9));
}
int steps_down(double length, double spacing) {
  return static_cast<int>(std::floor(length / spacing + 1e-9));
}

void validate(const WoundSearch& s) {
  const auto positive = [](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream m;
      m << "wound search: " << what << " must be positive and finite, got " << v;
      throw Error(m.str());
    }
  };
  positive(s.search_radius, "search_radius");
  positive(s.threshold, "threshold");
  positive(s.grid_spacing, "grid_spacing");
  positive(s.rim_margin, "rim_margin");
  if (!std::isfinite(s.smoothing) || s.smoothing < 0.0) {
    throw Error("wound search: smoothing must be non-negative and finite, got " +
                std::to_string(s.smoothing));
  }
  if (!(s.rim_fraction > 0.0 && s.rim_fraction < 1.0)) {
    throw Error("wound search: rim_fraction must be in (0, 1), got " +
                std::to_string(s.rim_fraction));
  }
  if (s.max_iterations < 1) throw Error("wound search: max_iterations must be >= 1");
  if (!s.centre.allFinite()) throw Error("wound search: the centre is not finite");
  if (s.search_radius / s.grid_spacing > 0.5 * std::sqrt(kMaxNodes)) {
    throw Error("wound search: search_radius / grid_spacing gives more than 1e6 grid nodes");
  }
}

// The median length, in the skin frame's xy plane, of the edges of the
// faces that face up over the searched square; 0 when there are none. A
// regular grid of cells cut into two triangles gives its cells' side.
double facet_size(const SkinChart& chart, const WoundSearch& s) {
  const TriangleMesh& mesh = chart.surface().mesh();
  const Eigen::Isometry3d to_skin = chart.frame().inverse();
  std::vector<double> edges;
  for (int f = 0; f < mesh.face_count(); ++f) {
    Eigen::Matrix3d c;
    for (int j = 0; j < 3; ++j) c.col(j) = to_skin * mesh.vertices.col(mesh.faces(j, f));
    const Eigen::Vector2d mid = c.topRows<2>().rowwise().mean();
    if (((mid - s.centre).array().abs() > s.search_radius).any()) continue;
    if ((c.col(1) - c.col(0)).cross(c.col(2) - c.col(0)).z() <= 0.0) continue;
    for (int j = 0; j < 3; ++j) edges.push_back((c.col((j + 1) % 3) - c.col(j)).head<2>().norm());
  }
  if (edges.empty()) return 0.0;
  const auto median = edges.begin() + static_cast<std::ptrdiff_t>(edges.size() / 2);
  std::nth_element(edges.begin(), median, edges.end());
  return *median;
}

struct Heights {
  Grid2 grid;
  Eigen::VectorXd z;      // m, 0 where missed
  Eigen::VectorXd valid;  // 1 on the skin, 0 missed
};

Heights sample_heights(const SkinChart& chart, const WoundSearch& s) {
  Heights h;
  const int half = steps_up(s.search_radius, s.grid_spacing);
  h.grid.nx = h.grid.ny = 2 * half + 1;
  h.grid.spacing = s.grid_spacing;
  h.grid.origin = s.centre - half * s.grid_spacing * Eigen::Vector2d::Ones();
  const int n = h.grid.nx * h.grid.ny;
  h.z = Eigen::VectorXd::Zero(n);
  h.valid = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < h.grid.ny; ++j) {
    for (int i = 0; i < h.grid.nx; ++i) {
      const std::optional<ChartPoint> p = chart.at(h.grid.node(i, j));
      if (!p) continue;
      h.z(h.grid.index(i, j)) = p->point.z();
      h.valid(h.grid.index(i, j)) = 1.0;
    }
  }
  return h;
}

// the plate's bending of third order, sum b_xxx^2 + 3 b_xxy^2 + 3 b_xyy^2 +
// b_yyy^2 (the same in every direction), as D^T D with D the third
// differences on the grid: it bends any polynomial of degree 2 nowhere, so a
// fill follows the skin's curvature and its change across the depression
Eigen::SparseMatrix<double> plate_bending(const Grid2& g) {
  std::vector<Eigen::Triplet<double>> rows;
  int row = 0;
  // the difference kernel kx (along x) times ky (along y), at every place it fits
  const auto add = [&](const std::vector<double>& kx, const std::vector<double>& ky, double w) {
    const int sx = static_cast<int>(kx.size()), sy = static_cast<int>(ky.size());
    for (int j = 0; j + sy <= g.ny; ++j) {
      for (int i = 0; i + sx <= g.nx; ++i, ++row) {
        for (int b = 0; b < sy; ++b) {
          for (int a = 0; a < sx; ++a)
            rows.emplace_back(row, g.index(i + a, j + b), w * kx[a] * ky[b]);
        }
      }
    }
  };
  const double r3 = std::sqrt(3.0);
  add({-1, 3, -3, 1}, {1}, 1.0);
  add({1, -2, 1}, {-1, 1}, r3);
  add({-1, 1}, {1, -2, 1}, r3);
  add({1}, {-1, 3, -3, 1}, 1.0);
  Eigen::SparseMatrix<double> d(row, g.nx * g.ny);
  d.setFromTriplets(rows.begin(), rows.end());
  return Eigen::SparseMatrix<double>(d.transpose() * d);
}

// the plate over the unknown nodes that meets the skin at every known node:
// its least bending with b = z where known
Eigen::VectorXd plate_fill(const Eigen::SparseMatrix<double>& plate, const Heights& h,
                           const std::vector<char>& unknown) {
  const int n = static_cast<int>(unknown.size());
  std::vector<int> slot(n, -1);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    if (unknown[k]) slot[k] = m++;
  }
  Eigen::VectorXd b = h.z;
  if (m == 0) return b;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for (int c = 0; c < plate.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(plate, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (slot[r] < 0) continue;
      if (slot[c] >= 0) {
        entries.emplace_back(slot[r], slot[c], it.value());
      } else {
        rhs(slot[r]) -= it.value() * h.z(c);
      }
    }
  }
  Eigen::SparseMatrix<double> a(m, m);
  a.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) {
    throw Error("wound search: the skin around the depression does not hold the fit");
  }
  const Eigen::VectorXd x = solver.solve(rhs);
  for (int k = 0; k < n; ++k) {
    if (slot[k] >= 0) b(k) = x(slot[k]);
  }
  return b;
}

// the heights smoothed over `length` (m): the z that minimises
// sum over the skin's nodes (z - z_sampled)^2 + (length / spacing)^6 times
// the plate's bending of third order. The bending leaves any polynomial of
// degree 2 alone, so the skin's own curvature is kept, and damps what
// changes over fewer than about `length` (a scan's noise); nodes without
// skin take the smooth continuation and stay left out of the fit.
Eigen::VectorXd smoothed(const Heights& h, const Eigen::SparseMatrix<double>& plate,
                         double length) {
  const double lambda = std::pow(length / h.grid.spacing, 6);
  Eigen::SparseMatrix<double> a = lambda * plate;
  for (int k = 0; k < a.rows(); ++k) a.coeffRef(k, k) += h.valid(k);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success) {
    throw Error("wound search: the scan's heights do not hold the smoothing");
  }
  return solver.solve(h.valid.cwiseProduct(h.z));
}

// the 4-connected parts of the nodes marked deep, as a part number per node (-1: none)
std::vector<int> deep_parts(const Grid2& g, const std::vector<char>& deep, int& parts) {
  std::vector<int> part(deep.size(), -1);
  parts = 0;
  std::vector<int> stack;
  for (int start = 0; start < static_cast<int>(deep.size()); ++start) {
    if (!deep[start] || part[start] >= 0) continue;
    part[start] = parts;
    stack.push_back(start);
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const int i = k % g.nx, j = k / g.nx;
      const int around[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : around) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= g.nx || n[1] >= g.ny) continue;
        const int m = g.index(n[0], n[1]);
        if (deep[m] && part[m] < 0) {
          part[m] = parts;
          stack.push_back(m);
        }
      }
    }
    ++parts;
  }
  return part;
}

}  // namespace

namespace {

// the part holding the node at the centre, else the largest; -1 when there is none
int chosen_part(const Grid2& g, const std::vector<int>& part, int parts) {
  if (parts == 0) return -1;
  const int centre = part[g.index(g.nx / 2, g.ny / 2)];
  if (centre >= 0) return centre;
  std::vector<int> size(parts, 0);
  for (int p : part) {
    if (p >= 0) ++size[p];
  }
  return static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
}

// the chosen part of the nodes where `deep`, or nothing
std::vector<char> part_of(const Grid2& g, const std::vector<char>& deep) {
  int parts = 0;
  const std::vector<int> part = deep_parts(g, deep, parts);
  const int chosen = chosen_part(g, part, parts);
  std::vector<char> out(deep.size(), 0);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = chosen >= 0 && part[k] == chosen;
  return out;
}

// the nodes within radius (m) of a marked node
std::vector<char> dilated(const Grid2& g, const std::vector<char>& marked, double radius) {
  const int w = steps_down(radius, g.spacing);
  const double r2 = (radius / g.spacing) * (radius / g.spacing) * (1.0 + 1e-9);
  std::vector<char> out(marked.size(), 0);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      if (!marked[g.index(i, j)]) continue;
      for (int dj = -w; dj <= w; ++dj) {
        for (int di = -w; di <= w; ++di) {
          const int ii = i + di, jj = j + dj;
          if (di * di + dj * dj > r2 || ii < 0 || jj < 0 || ii >= g.nx || jj >= g.ny) continue;
          out[g.index(ii, jj)] = 1;
        }
      }
    }
  }
  return out;
}

std::string where(const WoundSearch& s) {
  std::ostringstream m;
  m.precision(4);
  m << "within " << 1e3 * s.search_radius << " mm of (" << 1e3 * s.centre.x() << ", "
    << 1e3 * s.centre.y() << ") mm";
  return m.str();
}

[[noreturn]] void no_depression(const WoundSearch& s, double depth) {
  std::ostringstream m;
  m.precision(4);
  m << "wound search: no skin lies more than " << 1e3 * depth
    << " mm below the fit of the skin around it " << where(s) << " (threshold " << 1e3 * s.threshold
    << " mm)";
  throw Error(m.str());
}

enum class Settled { found, none, reaches_edge };

struct Depression {
  Eigen::VectorXd depth;     // below the fit, m
  std::vector<char> extent;  // deeper than rim_fraction of the threshold, the chosen part
  int iterations = 0;
  Settled settled = Settled::none;
};

// the fit over the unknown nodes, then over the chosen part grown by
// rim_margin, again until that part stops changing or leaves `inside`
void settle(const Heights& h, const WoundSearch& s, const Eigen::SparseMatrix<double>& plate,
            std::vector<char> unknown, const std::vector<char>& inside, Depression& d) {
  for (int it = 1;; ++it, ++d.iterations) {
    d.depth = plate_fill(plate, h, unknown) - h.z;
    std::vector<char> deep(unknown.size(), 0);
    for (std::size_t k = 0; k < deep.size(); ++k)
      deep[k] = h.valid(k) > 0.0 && d.depth(k) > s.rim_fraction * s.threshold;
    d.extent = part_of(h.grid, deep);
    d.settled = std::find(d.extent.begin(), d.extent.end(), 1) == d.extent.end() ? Settled::none
                                                                                 : Settled::found;
    if (d.settled == Settled::none) return;
    std::vector<char> next = dilated(h.grid, d.extent, s.rim_margin);
    for (std::size_t k = 0; k < next.size(); ++k) {
      if (next[k] && !inside[k]) {
        d.settled = Settled::reaches_edge;
        return;
      }
      next[k] = (next[k] && unknown[k]) || h.valid(k) == 0.0;
    }
    if (next == unknown || it >= s.max_iterations) return;
    unknown = next;
  }
}

// The fit over the depression and rim_margin around it, from the skin
// beyond. A window around the centre grows by rim_margin at a time; in each,
// the fit first spans all of it but a border of rim_margin, then settles.
// A window inside the depression sees no depth (the plate continues its
// walls), one cut by a bump or by the depression gives a part that reaches
// its border: the first window whose part stays inside it is the answer.
Depression depression(const Heights& h, const WoundSearch& s,
                      const Eigen::SparseMatrix<double>& plate) {
  const Grid2& g = h.grid;
  const int band = steps_up(s.rim_margin, g.spacing);
  const int half = g.nx / 2;
  Depression d;
  for (int w = std::min(half, 2 * band);; w = std::min(half, w + band)) {
    std::vector<char> inside(h.z.size(), 0);
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const int k = g.index(i, j);
        inside[k] = std::max(std::abs(i - half), std::abs(j - half)) <= w - band;
        inside[k] |= h.valid(k) == 0.0;
      }
    }
    settle(h, s, plate, inside, inside, d);
    if (d.settled == Settled::found) return d;
    if (w == half) break;
  }
  if (d.settled == Settled::none) no_depression(s, s.rim_fraction * s.threshold);
  throw Error("wound search: the depression reaches the edge of the searched square (" + where(s) +
              "): search a larger radius");
}

}  // namespace

FoundWound find_wound(const SkinChart& chart, const WoundSearch& asked) {
  validate(asked);
  // the grid never finer than the surface's facets (wound_finder.hpp)
  WoundSearch search = asked;
  const double facets = facet_size(chart, asked);
  search.grid_spacing = std::max(asked.grid_spacing, facets);
  Heights h = sample_heights(chart, search);
  const Eigen::SparseMatrix<double> plate = plate_bending(h.grid);
  if (search.smoothing > 0.0) h.z = smoothed(h, plate, search.smoothing);
  const Depression d = depression(h, search, plate);
  const int n = static_cast<int>(d.depth.size());
  std::vector<char> deep(n, 0);
  for (int k = 0; k < n; ++k) deep[k] = d.extent[k] && d.depth(k) > search.threshold;
  const std::vector<char> chosen = part_of(h.grid, deep);
  if (std::find(chosen.begin(), chosen.end(), 1) == chosen.end())
    no_depression(search, search.threshold);

  // the contour at the threshold around the chosen part only
  FoundWound out;
  Eigen::VectorXd f(n);
  for (int k = 0; k < n; ++k) {
    f(k) =
        chosen[k] ? d.depth(k) - search.threshold : std::min(d.depth(k) - search.threshold, -1e-12);
    if (!h.valid(k)) f(k) = -search.threshold;
    if (chosen[k]) out.max_depth = std::max(out.max_depth, d.depth(k));
  }
  Polygons loops = grid_contours(h.grid, f);
  std::sort(loops.begin(), loops.end(),
            [](const Polyline2& a, const Polyline2& b) { return signed_area(a) > signed_area(b); });
  out.region = make_region(loops, "wound search");
  out.grid = h.grid;
  out.depth = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    if (d.extent[k] && h.valid(k)) out.depth(k) = std::max(d.depth(k), 0.0);
  }
  out.iterations = d.iterations;
  out.nodes = n;
  out.missed = n - static_cast<int>(h.valid.sum());
  out.facet_size = facets;
  out.grid_spacing = search.grid_spacing;
  return out;
}

}  // namespace ppfc::app
