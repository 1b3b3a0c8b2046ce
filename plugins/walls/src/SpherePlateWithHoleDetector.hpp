// Contacts between spheres (i) and plates with a hole (j), fixed or mobile.
// A sphere seated in the hole touches the whole rim circle; that contact is
// represented by two points, the rim points nearest to and farthest from the
// centre (in the plane through the axis and the centre), so a seated sphere
// is held symmetrically and one off-centre is pushed back in proportion to
// its offset, instead of being thrown from one side of the rim to the other.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::walls {

class SpherePlateWithHoleDetector : public ContactDetector {
public:
  SpherePlateWithHoleDetector() = default;
  explicit SpherePlateWithHoleDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
  unsigned maxPoints() const override { return 2; }
};

} // namespace vedo::walls
