#include "PolyhedronPolyhedronDetector.hpp"

#include "ContactWriter.hpp"
#include "ConvexCollision.hpp"
#include "Polyhedron.hpp"

namespace vedo::poly {

void PolyhedronPolyhedronDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                          Index firstPair, std::size_t n,
                                          ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  Manifold m;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar* ri = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar* rj = ctx.shapeB->row(b.shapeRow[p.j]);
    if ((xi - xj).norm() - ri[Polyhedron::Radius] - rj[Polyhedron::Radius] > ctx.maxGap) continue;
    const Mat3 Ri = b.q[p.i].toRotationMatrix(), Rj = b.q[p.j].toRotationMatrix();
    if (!collide(Polyhedron::mesh(ri), Polyhedron::mesh(rj), Ri.transpose() * Rj,
                 Ri.transpose() * (xj - xi), ctx.maxGap, m))
      continue;
    manifoldToWorld(m, Ri, xi);
    writeManifold(m, p.i, p.j, firstPair + Index(k), maxPoints(), 0, xi, xj, kFlat, out);
  }
}

} // namespace vedo::poly
