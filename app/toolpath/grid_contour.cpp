#include "toolpath/grid_contour.hpp"

#include <array>
#include <unordered_map>
#include <vector>

#include "ppfc/error.hpp"

namespace ppfc::app {
namespace {

// a cell's edges counter-clockwise: bottom, right, top, left, each from its
// first corner to its second; corners 0 (i, j), 1 (i + 1, j), 2 (i + 1, j + 1), 3 (i, j + 1)
constexpr std::array<std::array<int, 2>, 4> kEdges = {{{0, 1}, {1, 2}, {2, 3}, {3, 0}}};
constexpr std::array<std::array<int, 2>, 4> kCorner = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};

struct Crossings {
  std::vector<Eigen::Vector2d> points;
  std::unordered_map<long long, int> id;  // grid edge -> point
};

// the grid edge between two nodes as one number, the same from either cell
long long edge_key(const Grid2& g, int i0, int j0, int i1, int j1) {
  const int a = g.index(i0, j0), b = g.index(i1, j1);
  return static_cast<long long>(std::min(a, b)) * 2 + (std::abs(a - b) == 1 ? 0 : 1);
}

int crossing(const Grid2& g, const Eigen::VectorXd& f, Crossings& c, int i0, int j0, int i1,
             int j1) {
  const long long key = edge_key(g, i0, j0, i1, j1);
  const auto found = c.id.find(key);
  if (found != c.id.end()) return found->second;
  const double fa = f(g.index(i0, j0)), fb = f(g.index(i1, j1));
  const double t = fa / (fa - fb);
  c.points.push_back(g.node(i0, j0) + t * (g.node(i1, j1) - g.node(i0, j0)));
  const int id = static_cast<int>(c.points.size()) - 1;
  c.id.emplace(key, id);
  return id;
}

// each directed segment of cell (i, j): next[from] = to
void cell_segments(const Grid2& g, const Eigen::VectorXd& f, int i, int j, Crossings& c,
                   std::unordered_map<int, int>& next) {
  std::array<double, 4> v;
  for (int k = 0; k < 4; ++k) v[k] = f(g.index(i + kCorner[k][0], j + kCorner[k][1]));
  // crossings in counter-clockwise order; exits go from inside to outside
  std::array<int, 4> ids, exits;
  int n = 0;
  for (int e = 0; e < 4; ++e) {
    const int a = kEdges[e][0], b = kEdges[e][1];
    if ((v[a] > 0.0) == (v[b] > 0.0)) continue;
    ids[n] = crossing(g, f, c, i + kCorner[a][0], j + kCorner[a][1], i + kCorner[b][0],
                      j + kCorner[b][1]);
    exits[n++] = v[a] > 0.0 ? 1 : 0;
  }
  if (n == 0) return;
  // an exit goes to the next entry counter-clockwise where the inside joins
  // through the cell (always, with one piece of inside), else to the previous
  const bool joined = n == 2 || v[0] + v[1] + v[2] + v[3] > 0.0;
  for (int k = 0; k < n; ++k) {
    if (!exits[k]) continue;
    const int to = joined ? (k + 1) % n : (k + n - 1) % n;
    next[ids[k]] = ids[to];
  }
}

}  // namespace

Polygons grid_contours(const Grid2& g, const Eigen::VectorXd& f) {
  if (f.size() != static_cast<Eigen::Index>(g.nx) * g.ny) {
    throw Error("grid_contours: the field's size is not the grid's");
  }
  Crossings c;
  std::unordered_map<int, int> next;
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) cell_segments(g, f, i, j, c, next);
  }
  // the segments chained into loops
  Polygons loops;
  std::vector<char> used(c.points.size(), 0);
  for (int first = 0; first < static_cast<int>(c.points.size()); ++first) {
    if (used[first] || next.find(first) == next.end()) continue;
    std::vector<int> loop;
    for (int at = first; !used[at];) {
      used[at] = 1;
      loop.push_back(at);
      const auto to = next.find(at);
      if (to == next.end()) throw Error("grid_contours: a contour reaches the grid's border");
      at = to->second;
    }
    if (loop.size() < 3) continue;
    Polyline2 p(2, static_cast<Eigen::Index>(loop.size()));
    for (std::size_t k = 0; k < loop.size(); ++k)
      p.col(static_cast<Eigen::Index>(k)) = c.points[loop[k]];
    loops.push_back(p);
  }
  return loops;
}

}  // namespace ppfc::app
