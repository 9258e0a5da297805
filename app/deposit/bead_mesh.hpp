#pragma once

// The bead's top as a triangle mesh, for whatever takes the world as a mesh:
// a rescan of skin plus bead with the scan model (surface/scan.hpp), the
// surface a layer is planned on, the renders. Every grid cell with bead at a
// corner becomes two triangles through its four corners' tops (split along
// the diagonal from corner (i, j) to (i + 1, j + 1)), in rest coordinates,
// with the top's normals at the nodes (node_slope). Over the skin's
// own mesh it is the first surface a ray from above meets where there is
// bead (its edges come down to the skin's heights at bare corners); a cell
// whose top is not flat is met within the bilinear top's twist of where
// DepositedSurface::bead_ray meets it.

#include "deposit/deposited_surface.hpp"
#include "surface/mesh.hpp"

namespace ppfc::app {

// empty (no vertices) when that top has no bead
TriangleMesh bead_mesh(const DepositedSurface& surface, Top top);

// the skin's mesh (rest coordinates) with the bead's mesh added to it
TriangleMesh with_bead(const TriangleMesh& skin, const DepositedSurface& surface, Top top);

}  // namespace ppfc::app
