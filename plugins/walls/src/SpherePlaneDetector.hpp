// Contacts between spheres (i) and planes (j).
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::walls {

class SpherePlaneDetector : public ContactDetector {
public:
  SpherePlaneDetector() = default;
  explicit SpherePlaneDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::walls
