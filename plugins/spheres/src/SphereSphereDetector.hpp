// Sphere-sphere contacts: the hot path of every granular run, so a tight loop
// over plain arrays, rejecting far pairs on the squared distance.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::spheres {

class SphereSphereDetector : public ContactDetector {
public:
  SphereSphereDetector() = default;
  explicit SphereSphereDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::spheres
