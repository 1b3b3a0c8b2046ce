#include "SphereRoundedPlateDetector.hpp"

#include "RoundedPlate.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

void SphereRoundedPlateDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                        Index firstPair, std::size_t n, ContactBuffer& out) const {
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const SphereOnWall w = sphereOnWall(ctx, p);
    // The surface is the rectangle's offset: same nearest direction, the
    // distance less the sweeping radius.
    const SurfacePoint s = nearestOnBox(w.local, RoundedPlate::core(w.row));
    const Scalar rounding = w.row[RoundedPlate::Radius];
    const Scalar dist = s.distance - rounding;
    if (!(dist - w.r < ctx.maxGap)) continue;
    // Over the faces the plate is flat; beyond the rectangle's edges the
    // surface is a cylinder or (at a corner) a sphere of the sweeping radius.
    const bool rounded = std::abs(w.local.x()) > w.row[RoundedPlate::HalfX] ||
                         std::abs(w.local.y()) > w.row[RoundedPlate::HalfY];
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), w.xi, w.xj, w.r, w.rot * s.normal,
                     dist, rounded ? w.r * rounding / (w.r + rounding) : w.r);
    out.commit();
  }
}

} // namespace vedo::walls
