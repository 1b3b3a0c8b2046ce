// Contacts between spheres (i) and plates (j).
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::walls {

class SpherePlateDetector : public ContactDetector {
public:
  SpherePlateDetector() = default;
  explicit SpherePlateDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::walls
