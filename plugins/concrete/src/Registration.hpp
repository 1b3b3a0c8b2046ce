// What the plugin registers; outside Plugin.cpp so that tests can call it.
#pragma once

#include "vedo/Registry.hpp"

namespace vedo::concrete {
void registerConcrete(Registrar& r);
}
