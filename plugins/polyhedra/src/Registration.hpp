// Everything the polyhedra plugin registers, callable from tests.
#pragma once

#include "vedo/Registry.hpp"

namespace vedo::poly {
void registerAll(Registrar& r);
}
