// Physical constants (CODATA 2018 exact SI values) shared by the laws.
#pragma once

namespace vedo::colloids {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBoltzmann = 1.380649e-23;     // J/K
constexpr double kAvogadro = 6.02214076e23;     // 1/mol
constexpr double kElementary = 1.602176634e-19; // C
constexpr double kEpsilon0 = 8.8541878128e-12;  // F/m (CODATA 2018)

} // namespace vedo::colloids
