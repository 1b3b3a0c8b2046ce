// A triangle surface ready for contact: vertices welded (STL repeats them per
// facet), each triangle's unit normal, the edges with the faces that share
// them, each vertex's neighbours, the flat patches (connected coplanar
// triangles, which carry one contact and its history), and the grid. All in
// the body frame: the file's coordinates times the scale.
#pragma once

#include "MeshReader.hpp"
#include "TriangleGrid.hpp"
#include <array>
#include <string>
#include <vector>

namespace vedo::meshes {

struct TriangleMesh {
  std::string name; // the file, for messages
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<Vec3> normals;                   // unit, (b - a) x (c - a)
  std::vector<std::array<Index, 3>> triEdges;  // edge k joins corners k and k + 1
  std::vector<std::array<Index, 2>> edges;     // vertex pairs, lower index first
  std::vector<Index> edgeFaceStart, edgeFaces; // faces of edge e: [start[e], start[e+1])
  std::vector<Index> vertexStart, vertexNbrs;  // neighbours of vertex v, likewise
  std::vector<Index> patch;                    // per triangle
  Index patches = 0;
  std::size_t inconsistentEdges = 0; // shared edges whose faces disagree on orientation
  std::size_t boundaryEdges = 0, nonManifoldEdges = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); // bounding box
  Scalar radius = 0;                         // largest distance of a vertex from the origin
  TriangleGrid grid;
};

// Welds, checks and indexes `soup` scaled by `scale`; throws MeshFileError
// naming the triangle for empty meshes and degenerate triangles.
TriangleMesh buildMesh(const TriangleSoup& soup, Scalar scale, const std::string& name);

// Normals whose cosine is at least this are coplanar faces of one patch:
// float32 STL coordinates of a tilted plane leave ~1e-7 rad of scatter.
constexpr Scalar kCoplanarCos = 1 - 1e-10;

} // namespace vedo::meshes
