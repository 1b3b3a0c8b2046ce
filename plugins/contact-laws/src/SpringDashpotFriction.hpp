// The paper's ISwSDF: linear spring-dashpot in the normal direction, a linear
// tangential spring with history, a tangential dashpot and Coulomb friction
// (Cundall-Strack), capped exactly (vedo/law/TangentialSpring.hpp).
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"
#include "vedo/law/Cohesion.hpp"
#include "vedo/law/LinearSpringDashpot.hpp"
#include "vedo/law/RollingResistance.hpp"

namespace vedo::laws {

class SpringDashpotFriction final : public ImpactSolver {
public:
  explicit SpringDashpotFriction(const Params& p);
  static ParamSpecs specs();

  // The elastic tangential displacement xi (world frame, in the tangent
  // plane), then the rolling spring's torque (rolling: epsd only).
  unsigned stateSize() const override { return 3 + rolling_.stateSize(); }
  Scalar maxGap() const override { return cohesion_.range(); }
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

  // The contact time of two of the lightest bodies (independent of speed).
  std::vector<TimeStepEstimate> criticalTimeSteps(const TimeStepBasis& b) const override;
  Scalar peakOverlap(const TimeStepBasis& b) const override {
    return b.mass > 0 ? b.speed * std::sqrt(0.5 * b.mass / sd_.kn) : 0; // undamped: v / omega
  }

  Scalar normalStiffness() const { return sd_.kn; }
  Scalar tangentialStiffness() const { return sd_.kt; }
  Scalar normalDampingRatio() const { return sd_.zetaN; }
  Scalar tangentialDampingRatio() const { return sd_.zetaT; }

private:
  template <law::TangentialRule R>
  void run(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
           SolveTotals& totals) const;

  law::LinearSpringDashpot sd_;
  law::RollingResistance rolling_;
  law::Cohesion cohesion_;
  bool meanMass_;
  bool noTension_;
};

} // namespace vedo::laws
