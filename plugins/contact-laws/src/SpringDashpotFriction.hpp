// The paper's ISwSDF: linear spring-dashpot in the normal direction, a linear
// tangential spring with history, a tangential dashpot and Coulomb friction
// (Cundall-Strack).
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::laws {

class SpringDashpotFriction final : public ImpactSolver {
public:
  explicit SpringDashpotFriction(const Params& p);
  static ParamSpecs specs();

  // The elastic tangential displacement xi (world frame, in the tangent plane).
  unsigned stateSize() const override { return 3; }
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

  Scalar normalStiffness() const { return kn_; }
  Scalar tangentialStiffness() const { return kt_; }
  Scalar normalDampingRatio() const { return zetaN_; }
  Scalar tangentialDampingRatio() const { return zetaT_; }

private:
  Scalar kn_, kt_, zetaN_, zetaT_, mu_;
  Scalar cn_, ct_; // 2 zeta sqrt(k): the dashpot coefficient is c * sqrt(mass)
  bool meanMass_;
  bool noTension_;
};

} // namespace vedo::laws
