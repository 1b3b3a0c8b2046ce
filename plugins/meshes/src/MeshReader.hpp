// Reads a triangle surface from a file: STL (binary or ASCII) or Wavefront
// OBJ, told apart by content, never by extension. A reader of our own rather
// than a general importer (assimp): the input is untrusted, so every count is
// checked against the file's size and a cap before anything is allocated, and
// every fault names the triangle (and the line, in text formats) instead of
// being repaired in silence (assimp joins, drops and re-triangulates).
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vedo::meshes {

// A fault in a mesh file; the message names what is wrong and where (the
// caller prefixes the scenario location and the file name).
class MeshFileError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct TriangleSoup {
  std::string format;                          // "binary STL", "ASCII STL", "OBJ"
  std::vector<Vec3> vertices;                  // as in the file (STL: three per triangle)
  std::vector<std::array<Index, 3>> triangles; // indices into vertices
  std::vector<int> lines;                      // per triangle, its line (0 in binary files)
};

// "triangle 12 (line 85)" or "triangle 12": how messages name triangle k.
std::string triangleName(const TriangleSoup& s, std::size_t k);

// Reads `bytes` (the file's whole content) as one of the formats; at most
// maxTriangles triangles (and 3 maxTriangles vertices).
TriangleSoup parseMesh(const std::string& bytes, std::size_t maxTriangles);

// The bytes of the file at `path`, refusing files above the size maxTriangles
// triangles can take in any format (so a hostile file costs no memory).
std::string readMeshBytes(const std::string& path, std::size_t maxTriangles);

} // namespace vedo::meshes
