// A bonded linear spring along the normal that pulls and pushes, with an
// optional dashpot and an optional tensile strength after which it breaks.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::laws {

class TwoWaySpring final : public ImpactSolver {
public:
  explicit TwoWaySpring(const Params& p);
  static ParamSpecs specs();

  // [0] the overlap at bond creation, [1] 1 once the bond has broken.
  // The rest distance is d0 = r_i + r_j - state[0], and d0 - d equals
  // overlap - state[0]; keeping the overlap avoids the cancellation of
  // r_i + r_j - overlap and works for any shape pair (e.g. sphere-plate).
  unsigned stateSize() const override { return 2; }
  Scalar maxGap() const override { return std::numeric_limits<Scalar>::infinity(); }
  bool bonded() const override { return true; }
  void onCreate(const InteractionContext& ctx, const Contact& c, Scalar* state) const override;
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;
  bool broken(const Scalar* state) const override { return state[1] != 0; }

  // Distance between the centres at which the bond of this state is at rest.
  static Scalar restDistance(const BodyStore& b, const Contact& c, const Scalar* state) {
    return b.radius[c.i] + b.radius[c.j] - state[0];
  }

private:
  Scalar k_;
  Scalar c_; // 2 zeta sqrt(k): the dashpot coefficient is c_ sqrt(m*)
  Scalar maxTension_;
};

} // namespace vedo::laws
