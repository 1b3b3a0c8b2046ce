// Kinematics and classical formulas every contact law needs, kept in one
// place so that law plugins do not each carry their own copy.
#pragma once

#include "vedo/Contact.hpp"

#include <cmath>

namespace vedo {

// Velocity of i relative to j at the contact point (translation plus spin).
inline Vec3 contactVelocity(const Vec3* v, const Vec3* w, const Contact& c) {
  return (v[c.i] + w[c.i].cross(c.ri)) - (v[c.j] + w[c.j].cross(c.rj));
}

// Damping ratio of a linear spring-dashpot whose restitution is e, the
// contact ending when the overlap returns to zero.
inline Scalar dampingRatioFromRestitution(Scalar e) {
  const Scalar l = std::log(e);
  return -l / std::sqrt(3.14159265358979323846 * 3.14159265358979323846 + l * l);
}

} // namespace vedo
