// Polyhedron against the walls plugin's "plate": a box of half extents
// (half_length_x, half_length_y, thickness / 2) in the plate's frame (its row
// is {half_length_x, half_length_y, thickness}), through ConvexCollision.
#pragma once

#include "Manifold.hpp"
#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class PolyhedronPlateDetector : public ContactDetector {
public:
  explicit PolyhedronPlateDetector(const Params&) {}
  unsigned maxPoints() const override { return Manifold::kMax; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
