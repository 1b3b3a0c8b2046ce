// A compression-only linear spring along the normal, with an optional dashpot.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::laws {

class OneWaySpring final : public ImpactSolver {
public:
  explicit OneWaySpring(const Params& p);
  static ParamSpecs specs();

  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

private:
  Scalar k_;
  Scalar c_; // 2 zeta sqrt(k): the dashpot coefficient is c_ sqrt(m*)
};

} // namespace vedo::laws
