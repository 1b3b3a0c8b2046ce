// A linear spring with a linear dashpot along the normal:
//   F = k * overlap * n - c * v_n * n,   v_n = (v_i - v_j at the contact) . n
// c is an absolute coefficient (N s/m), not a damping ratio, so that the law
// stays the textbook one. The total may pull briefly while the bodies part.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace oot {

class LinearViscous final : public vedo::ImpactSolver {
public:
  explicit LinearViscous(const vedo::Params& p);
  static vedo::ParamSpecs specs();

  void solve(const vedo::InteractionContext& ctx, vedo::Contact* contacts, std::size_t n,
             vedo::Scalar* state, vedo::SolveTotals& totals) const override;

private:
  vedo::Scalar k_, c_;
};

} // namespace oot
