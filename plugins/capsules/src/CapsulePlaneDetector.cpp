#include "CapsulePlaneDetector.hpp"

#include "Capsule.hpp"
#include "SweptContact.hpp"

namespace vedo::capsules {

void CapsulePlaneDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                  Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar R = row[Capsule::Radius], L = row[Capsule::HalfLength];
    const Vec3 a = Capsule::axis(b.q[p.i]);
    const Vec3 normal = b.q[p.j] * Vec3::UnitZ();
    const Index pair = firstPair + Index(k);
    for (unsigned end = 0; end < 2; ++end) {
      const Vec3 e = xi + (end == 0 ? -L : L) * a;
      // One-sided, as for spheres: behind the plane is a deep contact.
      const Scalar dist = normal.dot(e - xj);
      if (!(dist - R < ctx.maxGap)) continue;
      Contact& c = out.slot();
      const Scalar overlap = R - dist;
      c.i = p.i;
      c.j = p.j;
      c.pair = pair;
      c.slot = 2 * pair + end;
      c.n = normal;
      c.overlap = overlap;
      c.radius = R; // the end's hemisphere on a flat plane
      const Vec3 point = e - (R - 0.5 * overlap) * normal;
      c.ri = point - xi;
      c.rj = point - xj;
      out.commit();
    }
  }
}

} // namespace vedo::capsules
