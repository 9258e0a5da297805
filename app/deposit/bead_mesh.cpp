#include "deposit/bead_mesh.hpp"

#include <cmath>
#include <vector>

namespace ppfc::app {

TriangleMesh bead_mesh(const DepositedSurface& surface, Top top) {
  const GridGeometry& g = surface.grid();
  const std::vector<double>& z = surface.top(top);
  const std::vector<double>& skin = surface.skin();
  // the cells with bead at a corner and skin at all four, and the nodes they use
  std::vector<int> vertex(g.size(), -1);
  std::vector<Eigen::Vector2i> cells;
  for (int j = 0; j + 1 < g.ny; ++j) {
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::size_t k[4] = {g.index(i, j), g.index(i + 1, j), g.index(i + 1, j + 1),
                                g.index(i, j + 1)};
      bool bead = false, whole = true;
      for (std::size_t n : k) {
        bead = bead || z[n] > skin[n];
        whole = whole && std::isfinite(z[n]);
      }
      if (!bead || !whole) continue;
      cells.emplace_back(i, j);
      for (std::size_t n : k) vertex[n] = 0;
    }
  }
  TriangleMesh m;
  int count = 0;
  for (int& v : vertex) v = v == 0 ? count++ : -1;
  m.vertices.resize(3, count);
  m.normals.resize(3, count);
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const int v = vertex[g.index(i, j)];
      if (v < 0) continue;
      const Eigen::Vector2d xy = g.node(i, j);
      m.vertices.col(v) = g.to_rest(Eigen::Vector3d(xy.x(), xy.y(), z[g.index(i, j)]));
      const Eigen::Vector3d normal(-node_slope(g, z, i, j, 1, 0), -node_slope(g, z, i, j, 0, 1),
                                   1.0);
      m.normals.col(v) = g.frame.linear() * normal.normalized();
    }
  }
  m.faces.resize(3, 2 * static_cast<Eigen::Index>(cells.size()));
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const int i = cells[c].x(), j = cells[c].y();
    const int a = vertex[g.index(i, j)], b = vertex[g.index(i + 1, j)],
              d = vertex[g.index(i + 1, j + 1)], e = vertex[g.index(i, j + 1)];
    m.faces.col(2 * c) << a, b, d;  // counter-clockwise seen from above
    m.faces.col(2 * c + 1) << a, d, e;
  }
  return m;
}

TriangleMesh with_bead(const TriangleMesh& skin, const DepositedSurface& surface, Top top) {
  const TriangleMesh bead = bead_mesh(surface, top);
  if (bead.vertex_count() == 0) return skin;
  TriangleMesh m;
  const int n = skin.vertex_count();
  m.vertices.resize(3, n + bead.vertex_count());
  m.vertices << skin.vertices, bead.vertices;
  m.normals.resize(3, n + bead.vertex_count());
  m.normals << skin.normals, bead.normals;
  m.faces.resize(3, skin.face_count() + bead.face_count());
  m.faces << skin.faces, (bead.faces.array() + n).matrix();
  return m;
}

}  // namespace ppfc::app
