// Entry of the polyhedra plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("polyhedra", "1.0.0", vedo::poly::registerAll)
