// The spheres plugin's "sphere" against a sieve: each wire near the sphere
// is a box in the sieve's frame, and the contact with it is the closest point
// of the box to the sphere's centre (the face of least penetration when the
// centre is inside). Wires are boxes that touch each other (the y segments
// end on the sides of the x wires); a closest point on such a shared face is
// inside the screen, and the neighbouring wire gives the real contact (at
// least as deep), so it is skipped: a sphere rolling across a crossing has
// one contact, a sphere sitting in an opening one per wire it rests on.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class SphereSieveDetector : public ContactDetector {
public:
  static constexpr unsigned kMaxPoints = 4;
  explicit SphereSieveDetector(const Params&) {}
  unsigned maxPoints() const override { return kMaxPoints; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::poly
