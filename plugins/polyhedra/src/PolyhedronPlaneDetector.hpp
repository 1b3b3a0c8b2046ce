// Polyhedron against the walls plugin's "plane" (through the body position,
// normal local +z, solid behind): every vertex below the plane is a point,
// reduced to the four that span the contact.
#pragma once

#include "Manifold.hpp"
#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class PolyhedronPlaneDetector : public ContactDetector {
public:
  explicit PolyhedronPlaneDetector(const Params&) {}
  unsigned maxPoints() const override { return Manifold::kMax; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
