// One Interaction kind: all pairs of one (shape A, shape B, IactModel), served
// by one ContactDetector and one ImpactSolver (the paper's Interaction and its
// shared-solver idea, at batch granularity). Pair history lives here, in one
// contiguous array parallel to the pair list.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/ImpactSolver.hpp"
#include <memory>
#include <string>
#include <vector>

namespace vedo {

struct InteractionGroup {
  std::string name; // "sphere|plate hertz-mindlin (grains-walls)"
  std::uint32_t shapeA = 0, shapeB = 0;
  std::uint32_t iactModel = 0;
  std::unique_ptr<ContactDetector> detector;
  std::unique_ptr<ImpactSolver> solver;
  unsigned maxPoints = 1;
  unsigned stateSize = 0;
  Scalar maxGap = 0;
  bool bonded = false;

  std::vector<PairRef> pairs;                     // candidates (or bonds), i has shape A
  std::vector<Scalar> state;                      // pairs * maxPoints * stateSize
  std::vector<std::uint8_t> live;                 // per slot: in contact at the last step
  std::vector<std::pair<BodyId, BodyId>> bondIds; // bonded groups only

  SolveTotals totals;            // of the last step
  std::uint64_t contactsNow = 0; // records handed to the solver, last step

  std::size_t slots() const { return pairs.size() * maxPoints; }
  // Values per pair in a checkpoint's history (GroupHistory): the state
  // block, then the live flags; 0 for a law without state.
  std::size_t historyWidth() const {
    return stateSize == 0 ? 0 : std::size_t(maxPoints) * (stateSize + 1);
  }
};

} // namespace vedo
