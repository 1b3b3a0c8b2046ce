// The parameters both motion laws share: the suspending medium and the
// optional plane confinement.
#pragma once

#include "vedo/Params.hpp"

namespace vedo::colloids {

inline ParamSpecs mediumSpecs() {
  ParamSpec mu = scalarParam("viscosity", "Pa s", 8.9e-4, 0, 1e6,
                             "dynamic viscosity mu of the medium (water at 25 C: 8.9e-4)");
  mu.minExclusive = true;
  return {mu, scalarParam("temperature", "K", 298.15, 0, 1e5, "temperature T of the bath"),
          scalarParam("fluid_density", "kg/m^3", 0, 0, 1e5,
                      "medium density for buoyancy: the field force on a sphere is "
                      "(m - rho_f 4/3 pi a^3) g (0: no buoyancy)"),
          textParam("plane", "none", {"none", "xy", "xz", "yz"},
                    "confine translation to this plane (rotation about its normal)")};
}

} // namespace vedo::colloids
