// Polyhedron against polyhedron: bounding-sphere rejection, then SAT and
// clipping (ConvexCollision) in the first body's frame.
#pragma once

#include "Manifold.hpp"
#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class PolyhedronPolyhedronDetector : public ContactDetector {
public:
  explicit PolyhedronPolyhedronDetector(const Params&) {}
  unsigned maxPoints() const override { return Manifold::kMax; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
