// An interaction mechanism (the paper's ISxxx classes): turns contact
// geometry into forces. One instance serves a whole Interaction group, so
// its parameters are those of the IactModel (per group pair).
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/InteractionContext.hpp"
#include <limits>
#include <string>
#include <vector>

namespace vedo {

// What a law's time-step estimate rests on: the lightest (smallest) body
// of its group pair and the largest impact speed expected.
struct TimeStepBasis {
  Scalar mass = 0;   // kg, of the lightest finite body (0: none)
  Scalar radius = 0; // m, of the smallest body
  Scalar speed = 0;  // m/s, largest expected relative impact speed
};
// One critical time of a law and the fraction of it a step may take.
struct TimeStepEstimate {
  std::string what; // "Rayleigh time", "Hertz contact time at 1.2 m/s"
  Scalar time = 0;  // s
  Scalar safeFraction = 0;
  std::string why; // the reason for the fraction, for the message
};

class ImpactSolver {
public:
  virtual ~ImpactSolver() = default;
  // Doubles of history kept per contact point (tangential spring, bond data).
  virtual unsigned stateSize() const { return 0; }
  // Range of the mechanism beyond touching: pairs with a gap below this are
  // handed to the solver (0 = touching only; infinity = always, for bonds).
  virtual Scalar maxGap() const { return 0; }
  // Acts only on explicit bonds made at assembly; such pairs are never searched.
  virtual bool bonded() const { return false; }
  // Called when a contact first appears (and for each bond at assembly);
  // state is zeroed before the call.
  virtual void onCreate(const InteractionContext&, const Contact&, Scalar* /*state*/) const {}
  // Set force and couple of every contact; update history in
  // state + contact.slot * stateSize().
  virtual void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
                     SolveTotals& totals) const = 0;
  // Whether a bond (or sticky contact) has ended and may be dropped.
  virtual bool broken(const Scalar* /*state*/) const { return false; }
  // Critical times of the mechanism (for `vedo-sim check`); none by default.
  virtual std::vector<TimeStepEstimate> criticalTimeSteps(const TimeStepBasis&) const { return {}; }
  // Peak overlap of two of the lightest bodies meeting at the basis' speed
  // (0: not estimated): a law too soft for the speeds fails by overlap
  // whatever the step.
  virtual Scalar peakOverlap(const TimeStepBasis&) const { return 0; }
};

} // namespace vedo
