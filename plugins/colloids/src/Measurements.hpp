// The colloid measurements (colloid-sediment, colloid-clusters).
#pragma once

#include "vedo/Registry.hpp"

namespace vedo::colloids {

void registerMeasurements(Registrar& r);

} // namespace vedo::colloids
