// Contacts between spheres (i) and capsules (j), fixed or mobile.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::capsules {

class SphereCapsuleDetector : public ContactDetector {
public:
  SphereCapsuleDetector() = default;
  explicit SphereCapsuleDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::capsules
