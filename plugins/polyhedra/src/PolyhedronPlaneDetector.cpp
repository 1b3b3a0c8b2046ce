#include "PolyhedronPlaneDetector.hpp"

#include "ContactWriter.hpp"
#include "Polyhedron.hpp"

namespace vedo::poly {

void PolyhedronPlaneDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                     Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  Manifold m;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Vec3 nrm = b.q[p.j] * Vec3::UnitZ();
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar h = nrm.dot(xi - xj);
    if (h - row[Polyhedron::Radius] > ctx.maxGap) continue;
    const ConvexMesh& mesh = Polyhedron::mesh(row);
    // The plane normal in the body frame: one rotation per pair, not per vertex.
    const Vec3 nb = b.q[p.i].conjugate() * nrm;
    const Mat3 R = b.q[p.i].toRotationMatrix();
    m.clear();
    m.normal = nrm;
    for (const Vec3& v : mesh.vertices) {
      const Scalar dist = h + nb.dot(v);
      if (dist < ctx.maxGap) m.add(xi + R * v - 0.5 * dist * nrm, -dist);
    }
    if (m.count == 0) continue;
    m.reduce();
    writeManifold(m, p.i, p.j, firstPair + Index(k), maxPoints(), 0, xi, xj, kFlat, out);
  }
}

} // namespace vedo::poly
