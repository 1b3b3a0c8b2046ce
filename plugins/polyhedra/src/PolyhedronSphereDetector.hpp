// Polyhedron against the spheres plugin's "sphere": the nearest point of the
// polyhedron's surface to the sphere centre (exact outside, the nearest face
// inside); one point per pair, as the sphere is curved.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

struct ConvexMesh;

// Signed distance from c to the surface of m (negative inside) and the
// outward unit direction from the surface point towards c.
struct SurfaceQuery {
  Scalar distance;
  Vec3 normal;
};
SurfaceQuery nearestSurface(const ConvexMesh& m, const Vec3& c);

class PolyhedronSphereDetector : public ContactDetector {
public:
  explicit PolyhedronSphereDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
