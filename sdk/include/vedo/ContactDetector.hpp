// Contact detection for one pair of shapes (the paper's CDxxx_yyy classes).
// Registered under the unordered pair of shape names ("sphere|plate").
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/InteractionContext.hpp"

namespace vedo {

class ContactDetector {
public:
  virtual ~ContactDetector() = default;
  // Contact points one pair can produce at most (polyhedra: several).
  virtual unsigned maxPoints() const { return 1; }
  // For each of the n pairs (their indices start at firstPair), write the
  // contact records of those whose gap is below ctx.maxGap, in pair order,
  // setting i, j, slot, pair, n, overlap, radius, ri, rj.
  virtual void detect(const InteractionContext& ctx, const PairRef* pairs, Index firstPair,
                      std::size_t n, ContactBuffer& out) const = 0;
};

} // namespace vedo
