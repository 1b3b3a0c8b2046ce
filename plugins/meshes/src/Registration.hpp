// What the meshes plugin registers; separate from the entry (Plugin.cpp) so
// that tests can register into a Registry of their own.
#pragma once

#include "vedo/Registry.hpp"

namespace vedo::meshes {

void registerAll(Registrar& r);

} // namespace vedo::meshes
