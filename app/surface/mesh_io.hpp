#pragma once

// Reading and writing triangle meshes: STL (binary and ASCII) and OBJ.

#include <string>

#include "surface/mesh.hpp"

namespace ppfc::app {

// Loads an .stl (binary or ASCII) or .obj file, multiplies coordinates by
// scale (file units to metres), merges duplicate STL vertices, drops
// degenerate triangles and unused vertices and computes smooth vertex
// normals. Throws ppfc::Error naming the file (and the line for ASCII
// formats) on anything unreadable, malformed or empty.
TriangleMesh load_mesh(const std::string& file, double scale = 1.0);

// The mesh as the bytes of a binary STL file (float32, face normals).
std::string to_binary_stl(const TriangleMesh& mesh);
// The mesh as OBJ text: v, vn (the vertex normals) and f, full precision.
std::string to_obj(const TriangleMesh& mesh);

// Write the files; throw ppfc::Error naming the file if that fails.
void write_binary_stl(const TriangleMesh& mesh, const std::string& file);
void write_obj(const TriangleMesh& mesh, const std::string& file);

}  // namespace ppfc::app
