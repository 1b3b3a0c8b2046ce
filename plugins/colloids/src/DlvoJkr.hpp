// The colloidal interaction mechanism of the paper's section 5.3: DLVO
// (Hamaker van der Waals + constant-potential double layer) at long range, a
// bridge below the cut-off gap h_c where DLVO is singular, and the JKR
// adhesive elastic contact at overlap.
//
// Normal force along the line of centres (positive = repulsive), gap h:
//  * range <= h:        0 (pairs beyond the influence range are not detected)
//  * h_c <= h < range:  F_DLVO(h) - F_DLVO(range), shifted so that the force
//                       vanishes continuously at the influence range
//  * 0 < h < h_c:       linear in h from F(h_c) to the JKR force at first
//                       touch, -4/3 pi W R* (continuous on approach)
//  * touching:          JKR on its stable branch (state: "in contact") until
//                       the neck breaks at delta_min < 0 (force -5/6 pi W R*);
//                       the force then jumps to the bridge value at that gap:
//                       the one discontinuity, the JKR hysteresis, whose
//                       energy (the adhesion hysteresis) is booked dissipated.
// The influence range is maxGap(), so the spheres plugin's sphere-sphere
// detector reports every pair within it.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"

namespace vedo::colloids {

class DlvoJkr final : public ImpactSolver {
public:
  explicit DlvoJkr(const Params& p);
  static ParamSpecs specs();

  // Per contact: [0] 1 while the JKR contact (and its neck) exists; [1], [2]
  // the DLVO force and energy at the range for this pair's radii, which shift
  // the law to vanish there (computed once in onCreate: they cost as much as
  // the law itself and depend only on the radii); [3] the JKR contact radius
  // of the last step, where the next step's root search starts.
  unsigned stateSize() const override { return 4; }
  Scalar maxGap() const override { return range_; }
  void onCreate(const InteractionContext& ctx, const Contact& c, Scalar* state) const override;
  void solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
             SolveTotals& totals) const override;

  struct Eval {
    Scalar force = 0;  // normal, positive = repulsive, N
    Scalar energy = 0; // interaction potential, zero beyond the range, J
    Scalar a = 0;      // JKR contact radius (0 when not touching), m
  };
  // The undamped law at overlap delta (negative: gap); updates the contact flag.
  Eval evaluate(Scalar delta, Scalar R1, Scalar R2, Scalar& inContact) const;
  // The same with the shift (DLVO force fr and energy ur at the range) given.
  Eval evaluate(Scalar delta, Scalar R1, Scalar R2, Scalar& inContact, Scalar fr, Scalar ur,
                Scalar aGuess = 0) const;

  // Unshifted DLVO force and energy (van der Waals + double layer) at gap h.
  Scalar dlvoForce(Scalar h, Scalar R1, Scalar R2) const;
  Scalar dlvoEnergy(Scalar h, Scalar R1, Scalar R2) const;
  // Both at once (shared exponential and geometry).
  void dlvo(Scalar h, Scalar R1, Scalar R2, Scalar& force, Scalar& energy) const;
  Scalar debyeLength() const { return 1 / kappa_; }
  Scalar effectiveYoung() const { return eStar_; }
  Scalar cutoffGap() const { return hc_; }

private:
  Scalar A_, psi_, kappa_, eps_, eStar_, W_, hc_, range_, damping_;
};

} // namespace vedo::colloids
