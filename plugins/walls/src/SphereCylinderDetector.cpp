#include "SphereCylinderDetector.hpp"

#include "Cylinder.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"
#include <limits>

namespace vedo::walls {

void SphereCylinderDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                    Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Scalar r = b.radius[p.i];
    const Vec3 xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeB->row(b.shapeRow[p.j]);
    const Scalar rc = row[Cylinder::Radius], halfLength = row[Cylinder::HalfLength];
    const Mat3 rot = b.q[p.j].toRotationMatrix();
    const Vec3 local = rot.transpose() * (xi - xj);

    SurfacePoint s;
    Scalar radius;
    if (Cylinder::inner(row)) {
      // Caps are not part of a tube: past its ends a sphere has left it.
      if (std::abs(local.z()) > halfLength) continue;
      s = nearestInsideTube(local, rc);
      // Concave contact; a sphere as wide as the tube has no finite R*.
      radius = rc > r ? r * rc / (rc - r) : std::numeric_limits<Scalar>::infinity();
    } else {
      s = nearestOnCylinder(local, rc, halfLength);
      radius = s.curved ? r * rc / (r + rc) : r;
    }
    if (!(s.distance - r < ctx.maxGap)) continue;
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), xi, xj, r, rot * s.normal,
                     s.distance, radius);
    out.commit();
  }
}

} // namespace vedo::walls
