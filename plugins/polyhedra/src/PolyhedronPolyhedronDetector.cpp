#include "PolyhedronPolyhedronDetector.hpp"

#include "ContactWriter.hpp"
#include "ConvexCollision.hpp"
#include "Polyhedron.hpp"

namespace vedo::poly {

namespace {
struct Work {
  PlacedMesh placed;
  CollideScratch scratch;
};
Work& work() {
  thread_local Work w;
  return w;
}
} // namespace

void PolyhedronPolyhedronDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                          Index firstPair, std::size_t n,
                                          ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  Work& w = work(); // once per batch: thread_local lookups cost a call in a plugin
  Manifold m;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar* ri = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar* rj = ctx.shapeB->row(b.shapeRow[p.j]);
    const Scalar reach = ri[Polyhedron::Radius] + rj[Polyhedron::Radius] + ctx.maxGap;
    if ((xi - xj).squaredNorm() > reach * reach) continue;
    const Mat3 Ri = b.q[p.i].toRotationMatrix(), Rj = b.q[p.j].toRotationMatrix();
    const ConvexMesh& A = Polyhedron::mesh(ri);
    w.placed.placeVertices(Polyhedron::mesh(rj), Ri.transpose() * Rj, Ri.transpose() * (xj - xi));
    // B's bounding box in A's frame against A's: A's frame axes separate
    // them, a cheap rejection before the separating axes.
    const Vec3 gap = Vec3::Constant(ctx.maxGap);
    if (((w.placed.lo - A.hi - gap).array() > 0).any() ||
        ((A.lo - w.placed.hi - gap).array() > 0).any())
      continue;
    w.placed.placeRest();
    if (!collide(viewOf(A), w.placed.view, ctx.maxGap, m, w.scratch)) continue;
    manifoldToWorld(m, Ri, xi);
    writeManifold(m, p.i, p.j, firstPair + Index(k), maxPoints(), 0, xi, xj, kFlat, out);
  }
}

} // namespace vedo::poly
