#include "SpherePlateDetector.hpp"

#include "Plate.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

void SpherePlateDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                 Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Scalar r = b.radius[p.i];
    const Vec3 xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
    const Mat3 rot = b.q[p.j].toRotationMatrix();
    const Vec3 local = rot.transpose() * (xi - xj);
    const SurfacePoint s =
        nearestOnBox(local, Plate::halfExtents(ctx.shapeB->row(b.shapeRow[p.j])));
    if (!(s.distance - r < ctx.maxGap)) continue;
    // Faces, edges and corners alike: the sphere's own curvature is all there is.
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), xi, xj, r, rot * s.normal,
                     s.distance, r);
    out.commit();
  }
}

} // namespace vedo::walls
