// Overdamped Brownian dynamics (Ermak-McCammon without hydrodynamic
// interactions), for time steps much longer than the momentum relaxation time
// m/zeta, where inertia is irrelevant:
//   x += F/zeta dt + sqrt(2 kT dt/zeta) N(0,1),  zeta = 6 pi mu a,
// and the orientation turns by T/zeta_r dt + sqrt(2 kT dt/zeta_r) N(0,1),
// zeta_r = 8 pi mu a^3. The whole move is made in kickDrift with the forces
// at the start of the step; velocities are set to the drift velocity F/zeta
// (angular: T/zeta_r) so that the output shows where bodies are heading.
#pragma once

#include "PlaneConstraint.hpp"
#include "vedo/MotionLaw.hpp"

namespace vedo::colloids {

class Brownian final : public MotionLaw {
public:
  explicit Brownian(const Params& p);
  static ParamSpecs specs();

  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* bodies,
                   std::size_t n) const override;
  // Nothing: the overdamped move has no second half.
  Scalar kick(const MotionContext&, BodyStore&, const Index*, std::size_t) const override {
    return 0;
  }

private:
  Scalar mu_, kT_, rhoFluid_;
  PlaneConstraint plane_;
};

} // namespace vedo::colloids
