// The kernel's generic measurements: they read only the body arrays, so they
// serve any shape and law (plugins add the specific ones).
//   plane-passage         bodies of a group beyond a plane: discharged mass, sieve passing
//   extent                furthest reach of a group along a direction, in a region: flow front,
//   heights granular-temperature  velocity fluctuation of a group
#pragma once

#include "vedo/Registry.hpp"

namespace vedo {

void registerBuiltinMeasurements(Registrar& r);

} // namespace vedo
