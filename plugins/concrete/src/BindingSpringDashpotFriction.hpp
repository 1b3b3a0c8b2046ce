// The paper's ISwSDF (linear spring-dashpot, tangential spring, Coulomb
// friction) plus the binding force of its concrete example (Section 5.2): a
// constant attraction F_b that holds two objects together once they have
// touched, so that only a pull-off force above F_b separates them.
//
// Per contact, with overlap delta (> 0 touching, < 0 gap):
//   not bound, delta <= 0:  no force (binding needs a touch first);
//   delta > 0:              bound; F_n = k_n delta - gamma_n v_n - F_b,
//                           tangential spring + dashpot capped at mu max(k_n delta - gamma_n v_n,
//                           0) (vedo/law/TangentialSpring.hpp; `tangential: liggghts` for the old
//                           cap);
//   bound, 0 < gap < d_c:   F_n = -F_b (tension of exactly F_b, no tangential force);
//   bound, gap >= d_c:      released, no force; a new touch binds again.
// maxGap() = d_c keeps bound pairs that open slightly in the solver's hands;
// beyond it the kernel drops the record and its history. A pull P < F_b
// leaves a net attraction F_b - P in the gap, so the pair closes again; a
// pull P > F_b drives the gap past d_c and the bond releases.
//
// Energy: the elastic energy is that of the springs; the work of the
// dashpots, of sliding and of the binding force is booked as dissipated (the
// binding part is negative when a pair snaps together, positive when it is
// pulled apart), so that kinetic + elastic + dissipated is conserved.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"
#include "vedo/law/LinearSpringDashpot.hpp"

namespace vedo::concrete {

class BindingSpringDashpotFriction final : public ImpactSolver {
public:
  explicit BindingSpringDashpotFriction(const Params& p);
  static ParamSpecs specs();

  // Tangential elastic displacement xi (3, world frame) and the bound flag.
  enum { XiX, XiY, XiZ, Bound, StateSize };
  unsigned stateSize() const override { return StateSize; }
  Scalar maxGap() const override { return capture_; }
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

  Scalar normalDampingRatio() const { return sd_.zetaN; }
  Scalar tangentialStiffness() const { return sd_.kt; }
  Scalar bindingForce() const { return fb_; }
  Scalar captureDistance() const { return capture_; }

private:
  template <law::TangentialRule R>
  void run(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
           SolveTotals& totals) const;

  law::LinearSpringDashpot sd_;
  Scalar fb_, capture_;
};

} // namespace vedo::concrete
