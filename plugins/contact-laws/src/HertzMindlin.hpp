// Hertz-Mindlin without slip, with a tangential spring history and Coulomb
// sliding: the benchmark's reference law (CASE.md section 4, LIGGGHTS 3.8
// `model hertz tangential history`). The moduli are one material's E and nu,
// or the pair's effective E* and G* (given, or mixed from `materials:`). The
// Coulomb cap is exact by default (vedo/law/TangentialSpring.hpp);
// `tangential: liggghts` gives LIGGGHTS' rule for benchmark parity.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"
#include "vedo/law/Cohesion.hpp"
#include "vedo/law/RollingResistance.hpp"
#include "vedo/law/TangentialSpring.hpp"

namespace vedo::laws {

class HertzMindlin final : public ImpactSolver {
public:
  explicit HertzMindlin(const Params& p);
  static ParamSpecs specs();

  // The tangential history xi (world frame, in the tangent plane), then the
  // rolling spring's torque (epsd only).
  unsigned stateSize() const override { return 3 + rolling_.stateSize(); }
  Scalar maxGap() const override { return cohesion_.range(); }
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

  // Rayleigh time (when E and nu are those of one material) and the Hertz
  // contact time of two of the lightest bodies at the impact speed.
  std::vector<TimeStepEstimate> criticalTimeSteps(const TimeStepBasis& b) const override;
  Scalar peakOverlap(const TimeStepBasis& b) const override;

  Scalar effectiveYoung() const { return yStar_; } // Y*
  Scalar effectiveShear() const { return gStar_; } // G*
  Scalar beta() const { return beta_; }

  // Per contact, with s = sqrt(R* delta) and sm = sqrt(s m*):
  // k_n = kn0 s, k_t = kt0 s, gamma_n = gn0 sm, gamma_t = gt0 sm.
  struct Coefficients {
    Scalar mu, kn0, kt0, gn0, gt0;
    bool noTension;
    unsigned stride; // doubles of history per contact
    const law::RollingResistance* rolling;
    const law::Cohesion* cohesion;
  };

private:
  Scalar yStar_, gStar_, beta_, mu_;
  Scalar E_ = 0, nu_ = 0; // one material's, if given so
  law::TangentialRule rule_;
  law::RollingResistance rolling_;
  law::Cohesion cohesion_;
  bool noTension_;
  Scalar kn0_, kt0_, gn0_, gt0_;
};

} // namespace vedo::laws
