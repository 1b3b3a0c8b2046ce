#include "SphereMeshDetector.hpp"

#include "Mesh.hpp"
#include "MeshContacts.hpp"
#include <algorithm>

namespace vedo::meshes {

void SphereMeshDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                Index firstPair, std::size_t n, ContactBuffer& out) const {
  thread_local std::vector<Index> near;
  thread_local std::vector<MeshHit> hits;
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Scalar r = b.radius[p.i];
    const Vec3 xj = (p.image != 0 && ctx.images) ? Vec3(b.x[p.j] + ctx.images[p.image]) : b.x[p.j];
    const Mat3 rot = b.q[p.j].toRotationMatrix();
    const Vec3 local = rot.transpose() * (xi - xj);
    const TriangleMesh& m = Mesh::mesh(ctx.shapeB->row(b.shapeRow[p.j]));
    meshContacts(m, local, r + ctx.maxGap, kMaxPoints, near, hits);
    if (hits.empty()) continue;
    // Slots by patch, in key order so that a clash resolves the same way
    // every step the same contacts exist.
    std::sort(hits.begin(), hits.end(), [](const MeshHit& a, const MeshHit& c) {
      return a.key != c.key ? a.key < c.key : a.feature < c.feature;
    });
    unsigned used = 0; // bit per point
    const Index pair = firstPair + Index(k);
    for (const MeshHit& h : hits) {
      unsigned point = h.key % kMaxPoints;
      while (used & (1u << point)) point = (point + 1) % kMaxPoints;
      used |= 1u << point;
      Contact& c = out.slot();
      const Vec3 normal = rot * h.normal;
      const Scalar overlap = r - h.distance;
      c.i = p.i;
      c.j = p.j;
      c.pair = pair;
      c.slot = pair * kMaxPoints + point;
      c.n = normal;
      c.overlap = overlap;
      // Faces are flat and edges and corners sharp: the sphere's own
      // curvature is all there is, as on the analytic plate.
      c.radius = r;
      // Halfway through the overlap, as for the analytic walls.
      c.ri = -(r - 0.5 * overlap) * normal;
      c.rj = xi + c.ri - xj;
      out.commit();
    }
  }
}

} // namespace vedo::meshes
