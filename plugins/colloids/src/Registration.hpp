// What the colloids plugin registers; separate from the entry (Plugin.cpp) so
// that tests can register into a Registry of their own.
#pragma once

#include "vedo/Registry.hpp"

namespace vedo::colloids {

void registerAll(Registrar& r);

} // namespace vedo::colloids
