// Internal to the kernel: one registration function per built-in measurement.
#pragma once

#include "vedo/BuiltinMeasurements.hpp"
#include "vedo/Measurement.hpp"
#include "vedo/Simulation.hpp"

#include <array>

namespace vedo::measurements {

void registerPlanePassage(Registrar& r);
void registerExtent(Registrar& r);
void registerGranularTemperature(Registrar& r);
void registerGridAverage(Registrar& r);
void registerPlaneFlux(Registrar& r);

} // namespace vedo::measurements
