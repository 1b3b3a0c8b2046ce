#include "SphereSphereDetector.hpp"

#include <cassert>
#include <cmath>

namespace vedo::spheres {

void SphereSphereDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                  Index firstPair, std::size_t n, ContactBuffer& out) const {
  // Hoisted so that the loop touches only raw arrays (no bounds checks, no
  // indirection through the vectors).
  const Vec3* x = ctx.bodies->x.data();
  const Scalar* radius = ctx.bodies->radius.data();
  const Vec3* images = ctx.images;
  const Scalar maxGap = ctx.maxGap;

  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    Vec3 d = x[p.i] - x[p.j];
    // Image 0 is the zero shift, so it is skipped (and images may be null).
    if (p.image != 0 && images != nullptr) d -= images[p.image];

    const Scalar ri = radius[p.i];
    const Scalar rj = radius[p.j];
    const Scalar reach = ri + rj + maxGap;
    const Scalar dist2 = d.squaredNorm();
    // Most candidates are out of range: decide on the square, no sqrt.
    if (!(reach > 0) || dist2 >= reach * reach) continue;

    assert(out.size() < out.capacity());
    const Scalar dist = std::sqrt(dist2);
    const Scalar overlap = ri + rj - dist;
    // Coincident centres have no direction; any unit normal is as good.
    const Vec3 normal = dist > 0 ? Vec3(d / dist) : Vec3::UnitX();

    Contact& c = out.slot();
    c.i = p.i;
    c.j = p.j;
    c.pair = firstPair + Index(k);
    c.slot = c.pair; // one point per pair
    c.n = normal;
    c.overlap = overlap;
    c.radius = ri * rj / (ri + rj);
    // Both branch vectors end at the middle of the overlap region.
    c.ri = -(ri - 0.5 * overlap) * normal;
    c.rj = (rj - 0.5 * overlap) * normal;
    out.commit();
  }
}

} // namespace vedo::spheres
