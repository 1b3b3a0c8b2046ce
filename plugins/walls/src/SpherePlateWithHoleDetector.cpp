#include "SpherePlateWithHoleDetector.hpp"

#include "HoleSurface.hpp"
#include "PlateWithHole.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

namespace {
// R* of a sphere on a hole's boundary: inside the concave wall as in a tube
// (finite only for spheres narrower than the hole), on the rim's edge the
// sphere's own.
Scalar holeRadius(const SurfacePoint& s, Scalar r, Scalar R) {
  return s.curved && R > r ? r * R / (R - r) : r;
}
} // namespace

void SpherePlateWithHoleDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                         Index firstPair, std::size_t n, ContactBuffer& out) const {
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const SphereOnWall w = sphereOnWall(ctx, p);
    const Vec3 h = Plate::halfExtents(w.row);
    const Scalar R = w.row[PlateWithHole::HoleRadius];
    const Index pair = firstPair + Index(k);
    const SurfacePoint s = nearestOnHoledPlate(w.local, h, R);
    if (s.distance - w.r < ctx.maxGap) {
      writeWallContact(out.slot(), p.i, p.j, pair, w.xi, w.xj, w.r, w.rot * s.normal, s.distance,
                       holeRadius(s, w.r, R));
      out.slot().slot = 2 * pair;
      out.commit();
    }
    // The far side of the rim, when the centre is over or in the hole.
    const Scalar rho = std::hypot(w.local.x(), w.local.y());
    if (!(rho < R)) continue;
    const SurfacePoint f = nearestOnHoleBoundary(w.local, rho, R, h.z(), -1.0);
    if (!(f.distance - w.r < ctx.maxGap)) continue;
    writeWallContact(out.slot(), p.i, p.j, pair, w.xi, w.xj, w.r, w.rot * f.normal, f.distance,
                     holeRadius(f, w.r, R));
    out.slot().slot = 2 * pair + 1;
    out.commit();
  }
}

} // namespace vedo::walls
