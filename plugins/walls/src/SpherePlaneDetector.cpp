#include "SpherePlaneDetector.hpp"

#include "Plane.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

void SpherePlaneDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                 Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Scalar r = b.radius[p.i];
    const Vec3 xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
    const Vec3 normal = Plane::normal(b.q[p.j]);
    // One-sided: a centre behind the plane is a deep contact, never a flip.
    const Scalar dist = normal.dot(xi - xj);
    if (!(dist - r < ctx.maxGap)) continue;
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), xi, xj, r, normal, dist, r);
    out.commit();
  }
}

} // namespace vedo::walls
