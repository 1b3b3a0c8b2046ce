// The "polyhedral-contact" law, per contact point: a linear penalty spring
// on the point's depth (kn per point, so a face resting on four points has
// stiffness 4 kn), a dashpot giving the pair the requested restitution
// whatever its number of points, and Coulomb friction with a tangential
// spring per point (history: the spring's elongation, 3 doubles).
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::poly {

class PolyhedralContact : public ImpactSolver {
public:
  explicit PolyhedralContact(const Params& p);
  static ParamSpecs specs();
  unsigned stateSize() const override { return 3; }
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

private:
  Scalar kn_, kt_, zeta_, mu_;
};

} // namespace vedo::poly
