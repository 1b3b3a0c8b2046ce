#include "SphereCylinderDetector.hpp"

#include "Cylinder.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"
#include <limits>

namespace vedo::walls {

void SphereCylinderDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                    Index firstPair, std::size_t n, ContactBuffer& out) const {
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const SphereOnWall w = sphereOnWall(ctx, p);
    const Scalar r = w.r;
    const Scalar rc = w.row[Cylinder::Radius], halfLength = w.row[Cylinder::HalfLength];
    const Vec3& local = w.local;

    SurfacePoint s;
    Scalar radius;
    if (Cylinder::inner(w.row)) {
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
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), w.xi, w.xj, r, w.rot * s.normal,
                     s.distance, radius);
    out.commit();
  }
}

} // namespace vedo::walls
