#include "Jkr.hpp"
#include "Physics.hpp"

#include <algorithm>
#include <cmath>

namespace vedo::colloids {

Jkr::Jkr(double eStar, double work, double rStar) : eStar_(eStar), w_(work), r_(rStar) {
  // d delta/da = 0 at a^3 = pi W R*^2 / (8 E*); delta = 0 at a^3 = 2 pi W R*^2 / E*.
  aMin_ = std::cbrt(kPi * w_ * r_ * r_ / (8 * eStar_));
  a0_ = std::cbrt(2 * kPi * w_ * r_ * r_ / eStar_);
}

double Jkr::force(double a) const {
  return 4 * eStar_ * a * a * a / (3 * r_) - std::sqrt(8 * kPi * w_ * eStar_ * a * a * a);
}

double Jkr::overlap(double a) const {
  return a * a / r_ - std::sqrt(2 * kPi * w_ * a / eStar_);
}

double Jkr::energy(double a) const {
  // Integrating F(a) delta'(a) da term by term.
  // Powers by multiplication: std::pow was most of a contact's cost.
  const double a2 = a * a, a3 = a2 * a;
  return 8 * eStar_ * a3 * a2 / (15 * r_ * r_) -
         4.0 / 3.0 * std::sqrt(2 * kPi * w_ * eStar_) * a3 * std::sqrt(a) / r_ + kPi * w_ * a2;
}

double Jkr::contactRadius(double delta, double guess) const {
  if (!(delta > minOverlap())) return aMin_;
  // delta(a) is convex and increasing for a > aMin, so Newton started to the
  // right of the root converges monotonically from above. A contact's radius
  // of the previous step is such a start (or one doubling from it), a few
  // iterations from the root instead of a dozen.
  double a = guess > aMin_ ? guess : std::max(std::sqrt(r_ * std::max(delta, 0.0)), a0_);
  while (overlap(a) < delta) a *= 2;
  for (int it = 0; it < 60; ++it) {
    const double f = overlap(a) - delta;
    const double df = 2 * a / r_ - 0.5 * std::sqrt(2 * kPi * w_ / (eStar_ * a));
    const double next = std::max(a - f / df, aMin_);
    if (std::abs(next - a) <= 1e-14 * a) return next;
    a = next;
  }
  return a;
}

} // namespace vedo::colloids
