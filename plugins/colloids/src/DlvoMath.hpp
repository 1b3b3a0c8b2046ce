// Closed-form DLVO surface forces between two spheres of radii R1, R2 at
// surface gap h (centre distance r = R1 + R2 + h). Forces are along the line
// of centres, positive = repulsive, and each is exactly -dU/dh of its energy.
#pragma once

#include "Physics.hpp"
#include <cmath>

namespace vedo::colloids::dlvo {

// Debye length 1/kappa = sqrt(eps0 epsr kT / (2 NA e^2 I)) of a 1:1
// electrolyte of ionic strength I (mol/L; 1000 converts to mol/m^3).
inline double debyeLength(double ionicStrength, double temperature, double epsr) {
  return std::sqrt(kEpsilon0 * epsr * kBoltzmann * temperature /
                   (2 * kAvogadro * kElementary * kElementary * ionicStrength * 1000));
}

// Hamaker (Physica 4 (1937) 1058), the exact sphere-sphere expression:
// U = -A/6 [2R1R2/(r^2-(R1+R2)^2) + 2R1R2/(r^2-(R1-R2)^2)
//           + ln((r^2-(R1+R2)^2)/(r^2-(R1-R2)^2))].
// r^2 - (R1+R2)^2 is formed as h (h + 2(R1+R2)) so that it keeps its digits
// at small gaps.
inline double vdwEnergy(double h, double R1, double R2, double A) {
  const double s = R1 + R2, d = R1 - R2, r = s + h;
  const double P = h * (r + s), Q = r * r - d * d;
  return -A / 6 * (2 * R1 * R2 / P + 2 * R1 * R2 / Q + std::log(P / Q));
}

// -dU/dr, simplified: the bracket's derivative is -4 R1R2 r (1/P - 1/Q)^2 and
// Q - P = 4 R1R2, so F = -(32/3) A R1^3 R2^3 r / (P^2 Q^2) (attractive).
inline double vdwForce(double h, double R1, double R2, double A) {
  const double s = R1 + R2, d = R1 - R2, r = s + h;
  const double P = h * (r + s), Q = r * r - d * d;
  const double R1R2 = R1 * R2;
  return -32.0 / 3.0 * A * R1R2 * R1R2 * R1R2 * r / (P * P * Q * Q);
}

// Force and energy together (the solver's hot path): one logarithm.
inline void vdw(double h, double R1, double R2, double A, double& force, double& energy) {
  const double s = R1 + R2, d = R1 - R2, r = s + h;
  const double P = h * (r + s), Q = r * r - d * d;
  const double R1R2 = R1 * R2;
  energy = -A / 6 * (2 * R1R2 / P + 2 * R1R2 / Q + std::log(P / Q));
  force = -32.0 / 3.0 * A * R1R2 * R1R2 * R1R2 * r / (P * P * Q * Q);
}

// Electric double layer at constant surface potential, linear superposition
// of Hogg, Healy and Fuerstenau (Trans. Faraday Soc. 62 (1966) 1638), in the
// Derjaguin approximation with R* = R1R2/(R1+R2), eps = eps0 epsr, E = e^-kh:
// U = pi eps R* [2 psi1 psi2 ln((1+E)/(1-E)) + (psi1^2+psi2^2) ln(1-E^2)].
inline double edlEnergy(double h, double Rstar, double psi1, double psi2, double kappa,
                        double eps) {
  const double E = std::exp(-kappa * h);
  return kPi * eps * Rstar *
         (2 * psi1 * psi2 * std::log((1 + E) / (1 - E)) +
          (psi1 * psi1 + psi2 * psi2) * std::log1p(-E * E));
}

// -dU/dh = 2 pi eps kappa R* E/(1-E^2) [2 psi1 psi2 - (psi1^2+psi2^2) E];
// for psi1 = psi2 = psi this is 4 pi eps kappa R* psi^2 E/(1+E).
inline double edlForce(double h, double Rstar, double psi1, double psi2, double kappa, double eps) {
  const double E = std::exp(-kappa * h);
  return 2 * kPi * eps * kappa * Rstar * E / (1 - E * E) *
         (2 * psi1 * psi2 - (psi1 * psi1 + psi2 * psi2) * E);
}

// Equal potentials psi1 = psi2 = psi (the solver's case): the two logarithms
// above combine to U = 4 pi eps R* psi^2 ln(1 + E), F = kappa E/(1+E) of the
// same prefactor; force and energy from one exponential and one log1p.
inline void edlEqual(double h, double Rstar, double psi, double kappa, double eps, double& force,
                     double& energy) {
  const double E = std::exp(-kappa * h);
  const double c = 4 * kPi * eps * Rstar * psi * psi;
  energy = c * std::log1p(E);
  force = c * kappa * E / (1 + E);
}

} // namespace vedo::colloids::dlvo
