// Narrow phase between two convex meshes: separating axis test over the face
// normals of both and the edge pairs that form faces of the Minkowski
// difference (Gauss-map pruning, Gregorius 2013), then a contact manifold by
// clipping the incident face against the reference face (face contacts) or
// the closest points of two edges (edge-edge contacts).
//
// The core works on two meshes placed in one common frame (MeshView): the
// detectors place each body once per pair and reuse the placement, e.g. a
// polyhedron in a sieve's frame against every wire near it.
#pragma once

#include "ConvexMesh.hpp"
#include "Manifold.hpp"

namespace vedo::poly {

// A mesh's topology (faces, edges) with its geometry in some frame.
struct MeshView {
  const ConvexMesh* topology = nullptr;
  const Vec3* v = nullptr;    // vertices
  const Vec3* n = nullptr;    // face normals
  const Scalar* d = nullptr;  // face offsets
  const Vec3* arc = nullptr;  // edge arcs (ConvexMesh::arcs)
  Vec3 centre = Vec3::Zero(); // a point inside (the body's origin)
  Scalar radius = 0;          // bounding radius about centre
  std::size_t vertexCount() const { return topology->vertices.size(); }
  std::size_t faceCount() const { return topology->faces.size(); }
  std::size_t edgeCount() const { return topology->edges.size(); }
};

// A mesh in its own frame.
MeshView viewOf(const ConvexMesh& m);

// Storage for a mesh moved by x' = R x + t. Not copyable: the view points
// into its own arrays.
struct PlacedMesh {
  PlacedMesh() = default;
  PlacedMesh(const PlacedMesh&) = delete;
  PlacedMesh& operator=(const PlacedMesh&) = delete;
  std::vector<Vec3> v, n, arc;
  std::vector<Scalar> d;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); // bounding box of the vertices
  MeshView view;
  void place(const ConvexMesh& m, const Mat3& R, const Vec3& t) {
    placeVertices(m, R, t);
    placeRest();
  }
  // In two parts, so that a bounding-box rejection needs only the vertices.
  void placeVertices(const ConvexMesh& m, const Mat3& R, const Vec3& t);
  void placeRest(); // normals, offsets, arcs (after placeVertices)

private:
  Mat3 R_ = Mat3::Identity();
};

// An axis-aligned box of any centre and half extents, in the frame it is
// aligned with (a sieve wire, a plate): no per-use allocation.
class PlacedBox {
public:
  PlacedBox();
  PlacedBox(const PlacedBox&) = delete; // the view points into its own arrays
  PlacedBox& operator=(const PlacedBox&) = delete;
  void set(const Vec3& centre, const Vec3& half);
  const MeshView& view() const { return view_; }

private:
  ConvexMesh topo_;
  Vec3 v_[8];
  Scalar d_[6];
  MeshView view_;
};

// Per-thread working memory of the core.
struct CollideScratch {
  std::vector<Scalar> faceDots;
  std::vector<Vec3> poly[2];
};

// The core: A and B in one frame; the manifold is written in that frame with
// its normal from B towards A. Returns false (and an empty manifold) as soon
// as an axis separates them by more than maxGap.
bool collide(const MeshView& A, const MeshView& B, Scalar maxGap, Manifold& out, CollideScratch& s);

// B placed in A's frame by x_A = R x_B + t. The manifold is written in A's
// frame with its normal from B towards A.
bool collide(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t, Scalar maxGap,
             Manifold& out);

// The separation along the best axis only (negative: penetration depth) and
// that axis (from A towards B), for tests.
struct Separation {
  Scalar distance;
  Vec3 axis;
};
Separation separation(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t);

} // namespace vedo::poly
