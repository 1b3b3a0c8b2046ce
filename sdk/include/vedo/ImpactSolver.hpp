// An interaction mechanism (the paper's ISxxx classes): turns contact
// geometry into forces. One instance serves a whole Interaction group, so
// its parameters are those of the IactModel (per group pair).
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/InteractionContext.hpp"
#include <limits>

namespace vedo {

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
};

} // namespace vedo
