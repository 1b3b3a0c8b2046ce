// Contacts between spheres (i) and cylinders (j).
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::walls {

class SphereCylinderDetector : public ContactDetector {
public:
  SphereCylinderDetector() = default;
  explicit SphereCylinderDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::walls
