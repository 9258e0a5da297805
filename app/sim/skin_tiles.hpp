#pragma once

// MuJoCo 2.2 tests a ray against every triangle of a mesh whose bounding
// volume it enters (about 1 ms for a 30k-face skin), so the skin is loaded as
// tiles: one mesh geom per patch of the surface, of which a ray only tests
// the few it passes near.

#include <string>
#include <vector>

namespace ppfc::app {

// faces per tile when load_scene splits the skin
inline constexpr int kSkinTileFaces = 400;

// Splits a binary STL into binary STLs of about faces_per_tile faces each,
// on a grid over the triangles' centroids in the mesh's x-y plane (the skin
// frame's z is up, out of the skin). MuJoCo rejects a mesh of zero volume, so
// a planar patch is merged with its neighbours until it is not (a planar
// mesh as a whole stays one tile). The faces are copied unchanged.
// Throws ppfc::Error for text (ASCII) STL, a truncated file or no faces.
std::vector<std::string> split_stl_into_tiles(const std::string& stl, int faces_per_tile);

}  // namespace ppfc::app
