#include "SphereRoundedPlateDetector.hpp"

#include "RoundedPlate.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

void SphereRoundedPlateDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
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
    // The surface is the rectangle's offset: same nearest direction, the
    // distance less the sweeping radius.
    const SurfacePoint s = nearestOnBox(local, RoundedPlate::core(row));
    const Scalar rounding = row[RoundedPlate::Radius];
    const Scalar dist = s.distance - rounding;
    if (!(dist - r < ctx.maxGap)) continue;
    // Over the faces the plate is flat; beyond the rectangle's edges the
    // surface is a cylinder or (at a corner) a sphere of the sweeping radius.
    const bool rounded = std::abs(local.x()) > row[RoundedPlate::HalfX] ||
                         std::abs(local.y()) > row[RoundedPlate::HalfY];
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), xi, xj, r, rot * s.normal, dist,
                     rounded ? r * rounding / (r + rounding) : r);
    out.commit();
  }
}

} // namespace vedo::walls
