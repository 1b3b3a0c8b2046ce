// Critical times of contact laws, for the time-step check.
//   Rayleigh time (Li et al. 2005, after Rayleigh): a surface wave crosses
//     the body, T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766). Steps up to
//     0.2 T_R keep the energy transmitted by surface waves resolved (the
//     range used in practice is 0.1 - 0.4 T_R; 0.2 is the conservative end).
//   Hertz contact time at impact speed v (Johnson 1985, eq. 11.24):
//     t_H = 2.868 (m*^2 / (R* E*^2 v))^(1/5); a linear spring-dashpot:
//     t_c = pi / sqrt(k_n / m* - (zeta omega)^2). A step of t/20 resolves a
//     contact with at least 20 steps, the usual rule of thumb (the Hertz
//     impact test uses t/4000); t/10 is near the explicit scheme's limit.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include <cmath>
#include <sstream>

namespace vedo::law {

constexpr Scalar kRayleighFraction = 0.2;
constexpr Scalar kContactFraction = 1.0 / 20;

inline Scalar rayleighTime(Scalar R, Scalar rho, Scalar G, Scalar nu) {
  return 3.14159265358979323846 * R * std::sqrt(rho / G) / (0.1631 * nu + 0.8766);
}
inline Scalar hertzContactTime(Scalar mStar, Scalar rStar, Scalar eStar, Scalar v) {
  return 2.868265 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
}
// The elastic peak overlap: (15 m* v^2 / (16 E* sqrt(R*)))^(2/5).
inline Scalar hertzPeakOverlap(Scalar mStar, Scalar rStar, Scalar eStar, Scalar v) {
  return std::pow(15 * mStar * v * v / (16 * eStar * std::sqrt(rStar)), 0.4);
}
inline Scalar linearContactTime(Scalar mStar, Scalar kn, Scalar zeta) {
  const Scalar w0 = std::sqrt(kn / mStar);
  // Overdamped: the undamped half period, the shorter one.
  return 3.14159265358979323846 / (w0 * (zeta < 1 ? std::sqrt(1 - zeta * zeta) : Scalar(1)));
}

inline TimeStepEstimate rayleighEstimate(Scalar R, Scalar rho, Scalar G, Scalar nu) {
  return {"Rayleigh time", rayleighTime(R, rho, G, nu), kRayleighFraction,
          "surface waves across the smallest body resolved (0.1-0.4 T_R in use)"};
}
inline TimeStepEstimate contactEstimate(const std::string& what, Scalar t) {
  return {what, t, kContactFraction, "at least 20 steps per contact, the usual rule of thumb"};
}
inline std::string atSpeed(const std::string& what, Scalar v) {
  std::ostringstream s;
  s << what << " at " << v << " m/s";
  return s.str();
}

} // namespace vedo::law
