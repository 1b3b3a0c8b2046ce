// The contacts of a sphere with a triangle mesh, exact on flat patches: each
// triangle near the centre gives its nearest point, on its face, an edge or
// a corner, and only these count:
//  - a face point, once per flat patch (coplanar neighbours give the same
//    plane, so a sphere on a triangulated plane has the plane's one contact
//    whatever the triangulation);
//  - an edge point only if its direction lies in the edge's normal cone
//    (beyond every face that shares the edge: a convex edge; never on a flat
//    or concave one, where a face has it);
//  - a corner only if its direction points away from every edge at it (the
//    corner's normal cone: convex corners only);
//  - an edge or corner point whose direction is a touched face's normal is
//    that face's contact met at its border, and the face keeps it.
// Edges and corners are met by every triangle sharing them and count once.
// So a convex edge or corner gives one contact, a concave corner or groove
// one per face touched (the Voronoi-region rule of Kremmer and Favier 2001,
// also used by LIGGGHTS' active edges and Chrono DEM-Engine).
// Contact is two-sided: the normal points from the surface to the centre.
#pragma once

#include "ClosestPoint.hpp"
#include "TriangleMesh.hpp"
#include <vector>

namespace vedo::meshes {

struct MeshHit {
  Vec3 normal;     // unit, body frame, from the surface towards the centre
  Scalar distance; // of the centre from the surface (>= 0)
  Index key;       // the patch whose history the contact carries
  Index triangle;  // the triangle that found it
  Index feature;   // triangle (face), edge or vertex index
  Feature kind;
};

// The hits within `reach` of `centre` (body frame), deepest last kept if more
// than maxHits: the maxHits nearest are returned. `near` is scratch.
void meshContacts(const TriangleMesh& m, const Vec3& centre, Scalar reach, std::size_t maxHits,
                  std::vector<Index>& near, std::vector<MeshHit>& out);

// A lower bound of the distance of `p` (body frame) from the surface, exact
// when the surface is within a few grid cells.
Scalar surfaceDistanceBound(const TriangleMesh& m, const Vec3& p, std::vector<Index>& near);
// Whether a triangle of m comes closer to p than reach (both in the mesh's
// frame): only the grid cells within reach, up to the first such triangle.
bool surfaceWithin(const TriangleMesh& m, const Vec3& p, Scalar reach);

} // namespace vedo::meshes
