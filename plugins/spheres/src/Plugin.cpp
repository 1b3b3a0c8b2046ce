// Entry of the spheres plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("spheres", "1.0.0", vedo::spheres::registerAll)
