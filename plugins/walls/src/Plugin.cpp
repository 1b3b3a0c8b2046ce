// Entry of the walls plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("walls", "1.0.0", vedo::walls::registerAll)
