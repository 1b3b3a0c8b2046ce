// Polyhedron against a sieve: the polyhedron placed once in the sieve's
// frame, the wires its bounding box overlaps there, each an axis-aligned box
// through ConvexCollision; up to 4 points per wire and kMaxPoints per pair
// (the deepest and those that spread farthest from it), each with its
// wire's normal.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class PolyhedronSieveDetector : public ContactDetector {
public:
  static constexpr unsigned kMaxPoints = 16;
  explicit PolyhedronSieveDetector(const Params&) {}
  unsigned maxPoints() const override { return kMaxPoints; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
