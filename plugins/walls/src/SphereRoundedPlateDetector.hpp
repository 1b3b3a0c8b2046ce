// Contacts between spheres (i) and rounded plates (j), fixed or mobile.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::walls {

class SphereRoundedPlateDetector : public ContactDetector {
public:
  SphereRoundedPlateDetector() = default;
  explicit SphereRoundedPlateDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::walls
