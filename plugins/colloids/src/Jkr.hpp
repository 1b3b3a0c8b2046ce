// The JKR adhesive elastic contact (Johnson, Kendall, Roberts, Proc. R. Soc.
// A 324 (1971) 301) of two spheres, parametrised by the contact radius a:
//   F(a)     = 4 E* a^3 / (3 R*) - sqrt(8 pi W E* a^3)    (positive = repulsive)
//   delta(a) = a^2 / R* - sqrt(2 pi W a / E*)             (overlap)
// Only the branch a >= aMin (where d delta/da > 0) is stable under
// displacement control; the neck breaks at delta(aMin), force -5/6 pi W R*.
// The force is smallest at a_c, -3/2 pi W R*: the pull-off force under load
// control.
#pragma once

namespace vedo::colloids {

class Jkr {
public:
  // E*: 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2; W: work of adhesion; R*.
  Jkr(double eStar, double work, double rStar);

  double force(double a) const;
  double overlap(double a) const;
  // Integral of F d(delta) from a = 0 along the curve (a potential for F).
  double energy(double a) const;
  // Stiffness used for damping: the Hertzian dF/d(delta) = 2 E* a, finite
  // where the exact JKR slope is not (at aMin).
  double stiffness(double a) const { return 2 * eStar_ * a; }

  // Contact radius on the stable branch for an overlap >= minOverlap();
  // `guess` (e.g. the previous step's radius; 0: none) only speeds it up.
  double contactRadius(double delta, double guess = 0) const;
  double aMin() const { return aMin_; }
  double minOverlap() const { return overlap(aMin_); }
  double a0() const { return a0_; } // zero overlap, where contact is made

private:
  double eStar_, w_, r_;
  double aMin_, a0_;
};

} // namespace vedo::colloids
