#include "SpherePlateDetector.hpp"

#include "Plate.hpp"
#include "SurfacePoint.hpp"
#include "WallContact.hpp"

namespace vedo::walls {

void SpherePlateDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                 Index firstPair, std::size_t n, ContactBuffer& out) const {
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const SphereOnWall w = sphereOnWall(ctx, p);
    const SurfacePoint s = nearestOnBox(w.local, Plate::halfExtents(w.row));
    if (!(s.distance - w.r < ctx.maxGap)) continue;
    // Faces, edges and corners alike: the sphere's own curvature is all there is.
    writeWallContact(out.slot(), p.i, p.j, firstPair + Index(k), w.xi, w.xj, w.r, w.rot * s.normal,
                     s.distance, w.r);
    out.commit();
  }
}

} // namespace vedo::walls
