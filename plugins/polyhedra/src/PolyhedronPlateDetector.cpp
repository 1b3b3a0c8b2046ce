#include "PolyhedronPlateDetector.hpp"

#include "ContactWriter.hpp"
#include "ConvexCollision.hpp"
#include "Polyhedron.hpp"

namespace vedo::poly {

namespace {
struct Work {
  PlacedMesh placed;
  PlacedBox box;
  CollideScratch scratch;
};
Work& work() {
  thread_local Work w;
  return w;
}
} // namespace

void PolyhedronPlateDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                     Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  Work& w = work();
  Manifold m;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar* plate = ctx.shapeB->row(b.shapeRow[p.j]);
    const Vec3 h(plate[0], plate[1], 0.5 * plate[2]);
    const Mat3 Ri = b.q[p.i].toRotationMatrix(), Rj = b.q[p.j].toRotationMatrix();
    // Reject on the distance to the box before building anything.
    const Vec3 local = Rj.transpose() * (xi - xj);
    if ((local.cwiseAbs() - h).cwiseMax(0.0).norm() - row[Polyhedron::Radius] > ctx.maxGap)
      continue;
    // The polyhedron in the plate's frame: the plate is then an axis-aligned
    // box, and the polyhedron's bounding box against it is an exact test.
    const ConvexMesh& mesh = Polyhedron::mesh(row);
    w.placed.placeVertices(mesh, Rj.transpose() * Ri, local);
    const Scalar g = ctx.maxGap;
    if ((w.placed.lo.array() > (h.array() + g)).any() ||
        (w.placed.hi.array() < -(h.array() + g)).any())
      continue;
    w.placed.placeRest();
    w.box.set(Vec3::Zero(), h);
    if (!collide(w.placed.view, w.box.view(), g, m, w.scratch)) continue;
    manifoldToWorld(m, Rj, xj);
    writeManifold(m, p.i, p.j, firstPair + Index(k), maxPoints(), 0, xi, xj, kFlat, out);
  }
}

} // namespace vedo::poly
