// The effective properties of a pair of bodies (Johnson 1985, Contact
// Mechanics, ch. 4 and 7; Mindlin 1949), as LIGGGHTS' Yeff and Geff:
//   1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2,
//   1/G* = (2 - nu_1)/G_1 + (2 - nu_2)/G_2 with G = E / (2 (1 + nu)),
//   1/R* = 1/R_1 + 1/R_2, 1/m* = 1/m_1 + 1/m_2 (a wall: R, m infinite).
#pragma once

#include "vedo/Types.hpp"

namespace vedo::law {

inline Scalar effectiveYoung(Scalar E1, Scalar nu1, Scalar E2, Scalar nu2) {
  return 1 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
}
inline Scalar shearModulus(Scalar E, Scalar nu) {
  return E / (2 * (1 + nu));
}
inline Scalar effectiveShear(Scalar E1, Scalar nu1, Scalar E2, Scalar nu2) {
  return 1 / ((2 - nu1) / shearModulus(E1, nu1) + (2 - nu2) / shearModulus(E2, nu2));
}
// Harmonic mean of two radii or masses; infinity (a wall) drops out.
inline Scalar effectiveOf(Scalar a, Scalar b) {
  return 1 / (1 / a + 1 / b);
}

} // namespace vedo::law
