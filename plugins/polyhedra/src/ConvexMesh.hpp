// A convex polyhedron as the detectors need it: vertices, planar faces as
// counter-clockwise vertex loops (seen from outside), face planes and the
// edge list with both adjacent faces (for the Gauss-map edge test).
#pragma once

#include "vedo/Types.hpp"
#include <array>
#include <vector>

namespace vedo::poly {

struct ConvexMesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;       // CCW loops, outward normal by the right-hand rule
  std::vector<Vec3> normals;                 // unit outward normal per face
  std::vector<Scalar> offsets;               // normal . x = offset on the face plane
  std::vector<std::array<int, 4>> edges;     // {v0, v1, face left of v0->v1, face right}
  std::vector<Vec3> arcs;                    // per edge: normals[right] x normals[left], the
                                             // plane of its arc on the Gauss map
  Scalar radius = 0;                         // largest vertex distance from the origin
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); // bounding box of the vertices

  // Recomputes planes, edges, arcs and radius from vertices + faces.
  void finish();
  // Recomputes the arcs from the normals (after normals are set by hand).
  void finishArcs();
  // Largest separation of the vertices along d (the support value).
  Scalar support(const Vec3& d) const;
};

// Merges the coplanar triangles of a hull into polygons and builds a mesh.
ConvexMesh meshFromTriangles(const std::vector<Vec3>& points,
                             const std::vector<std::array<int, 3>>& triangles);

// An axis-aligned box of half extents h centred at the origin.
ConvexMesh boxMesh(const Vec3& h);
// Moves the vertices and planes of a mesh made by boxMesh to new half extents.
void resizeBox(ConvexMesh& m, const Vec3& h);

} // namespace vedo::poly
