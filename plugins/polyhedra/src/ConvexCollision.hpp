// Narrow phase between two convex meshes: separating axis test over the face
// normals of both and the edge pairs that form faces of the Minkowski
// difference (Gauss-map pruning, Gregorius 2013), then a contact manifold by
// clipping the incident face against the reference face (face contacts) or
// the closest points of two edges (edge-edge contacts).
#pragma once

#include "ConvexMesh.hpp"
#include "Manifold.hpp"

namespace vedo::poly {

// B is placed in A's frame by x_A = R x_B + t. The manifold is written in A's
// frame with its normal from B towards A. Returns false (and an empty
// manifold) when the separation exceeds maxGap.
bool collide(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t, Scalar maxGap,
             Manifold& out);

// The separation along the best axis only (negative: penetration depth) and
// that axis (from A towards B), for tests and quick rejection.
struct Separation {
  Scalar distance;
  Vec3 axis;
};
Separation separation(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t);

} // namespace vedo::poly
