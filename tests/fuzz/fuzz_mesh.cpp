// libFuzzer targets for skin meshes (surface/mesh_io.hpp): load_mesh on the
// input as a binary or ASCII STL file (fuzz_stl) or as an OBJ file
// (fuzz_obj), its vertices merged, degenerate faces dropped and normals made.
//   scripts/fuzz.sh    (the corpus: tests/fuzz/meshes/)

#include "fuzz_support.hpp"
#include "surface/mesh_io.hpp"

#ifndef PPFC_FUZZ_MESH_SUFFIX
#error "PPFC_FUZZ_MESH_SUFFIX: .stl or .obj"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = ppfc::fuzz::write_case(
      std::string("scenarios/fuzz_case") + PPFC_FUZZ_MESH_SUFFIX, data, size);
  return ppfc::fuzz::loads_or_refuses([&] { ppfc::app::load_mesh(file, 1e-3); });
}
