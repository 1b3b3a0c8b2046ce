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
  const BodyStore& b = *ctx.bodies;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Scalar r = b.radius[p.i];
    const Vec3 xj = shiftedCentre(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeB->row(b.shapeRow[p.j]);
    const Mat3 rot = b.q[p.j].toRotationMatrix();
    const Vec3 local = rot.transpose() * (xi - xj);
    const Vec3 h = Plate::halfExtents(row);
    const Scalar R = row[PlateWithHole::HoleRadius];
    const Index pair = firstPair + Index(k);
    const SurfacePoint s = nearestOnHoledPlate(local, h, R);
    if (s.distance - r < ctx.maxGap) {
      writeWallContact(out.slot(), p.i, p.j, pair, xi, xj, r, rot * s.normal, s.distance,
                       holeRadius(s, r, R));
      out.slot().slot = 2 * pair;
      out.commit();
    }
    // The far side of the rim, when the centre is over or in the hole.
    const Scalar rho = std::hypot(local.x(), local.y());
    if (!(rho < R)) continue;
    const SurfacePoint f = nearestOnHoleBoundary(local, rho, R, h.z(), -1.0);
    if (!(f.distance - r < ctx.maxGap)) continue;
    writeWallContact(out.slot(), p.i, p.j, pair, xi, xj, r, rot * f.normal, f.distance,
                     holeRadius(f, r, R));
    out.slot().slot = 2 * pair + 1;
    out.commit();
  }
}

} // namespace vedo::walls
