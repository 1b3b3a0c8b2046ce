// Contacts between capsules (i) and the walls plugin's one-sided planes (j:
// through the body position, normal local +z, an empty shape row). The
// distance of the capsule's axis segment from a plane is linear along it,
// so its least value is at an end: each end whose hemisphere reaches the
// plane is a contact, as a sphere of the capsule's radius there. A capsule
// lying flat rests on two points, one under each end, and carries no
// spurious torque; standing or tilted, it rests on one.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/Params.hpp"

namespace vedo::capsules {

class CapsulePlaneDetector : public ContactDetector {
public:
  explicit CapsulePlaneDetector(const Params&) {}
  unsigned maxPoints() const override { return 2; }
  void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair, std::size_t n,
              ContactBuffer& out) const override;
};

} // namespace vedo::capsules
