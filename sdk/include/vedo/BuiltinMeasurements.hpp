// The kernel's generic measurements: they read only the body arrays (and the
// captured contacts), so they serve any shape and law; plugins add the
// specific ones.
//   plane-passage: bodies of a group beyond a plane (discharged mass, sieve passing)
//   plane-flux: signed crossings of a plane and the mass rate through it
//   extent: furthest reach of a group along a direction in a region (flow front, heights)
//   granular-temperature: velocity fluctuation of a group
//   grid-average: packing fraction, velocity and stress fields on a grid
#pragma once

#include "vedo/Registry.hpp"

namespace vedo {

void registerBuiltinMeasurements(Registrar& r);

} // namespace vedo
