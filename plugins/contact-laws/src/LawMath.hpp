// Small helpers shared by the laws. Inline so that the hot loops stay free of
// calls.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Contact.hpp"
#include "vedo/Params.hpp"
#include <cmath>
#include <limits>

namespace vedo::laws {

constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
constexpr Scalar kPi = 3.14159265358979323846;

// Relative velocity of i with respect to j at the contact point.
inline Vec3 contactVelocity(const Vec3* v, const Vec3* w, const Contact& c) {
  return (v[c.i] + w[c.i].cross(c.ri)) - (v[c.j] + w[c.j].cross(c.rj));
}

// Damping ratio of a linear spring-dashpot whose restitution is e (contact
// ending when the overlap returns to zero).
inline Scalar dampingRatioFromRestitution(Scalar e) {
  const Scalar l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}

// Same spec with an exclusive lower bound (stiffnesses, moduli).
inline ParamSpec exclusiveMin(ParamSpec s) {
  s.minExclusive = true;
  return s;
}

} // namespace vedo::laws
