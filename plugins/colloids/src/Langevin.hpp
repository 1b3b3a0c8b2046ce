// Underdamped Langevin dynamics of spheres in a viscous medium:
//   m dv = (F + F_field) dt - zeta v dt + sqrt(2 zeta kT) dW,  zeta = 6 pi mu a,
// and the same for rotation with zeta_r = 8 pi mu a^3. Integrated with the
// Gronbech-Jensen-Farago (GJF) scheme (Mol. Phys. 111 (2013) 983), written in
// its half-step-velocity form (Gronbech-Jensen, Mol. Phys. 118 (2020)
// e1662506) so that it splits into the kernel's two half steps: the thermal
// part of the update needs only the step's one random impulse, drawn in
// kickDrift. GJF gives the exact drift velocity under a constant force, the
// exact Einstein diffusion and the exact Maxwell velocity variance of a free
// particle for any dt relative to m/zeta, and stays stable as zeta dt/m grows
// (the overdamped limit is Brownian dynamics).
#pragma once

#include "PlaneConstraint.hpp"
#include "vedo/MotionLaw.hpp"

namespace vedo::colloids {

class Langevin final : public MotionLaw {
public:
  explicit Langevin(const Params& p);
  static ParamSpecs specs();

  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* bodies,
                   std::size_t n) const override;
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* bodies,
              std::size_t n) const override;

  Scalar viscosity() const { return mu_; }
  Scalar kT() const { return kT_; }

private:
  Scalar mu_, kT_, rhoFluid_;
  PlaneConstraint plane_;
};

} // namespace vedo::colloids
