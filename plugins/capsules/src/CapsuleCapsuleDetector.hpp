// Contacts between two capsules, fixed or mobile.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::capsules {

class CapsuleCapsuleDetector : public ContactDetector {
public:
  CapsuleCapsuleDetector() = default;
  explicit CapsuleCapsuleDetector(const Params&) {}
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::capsules
