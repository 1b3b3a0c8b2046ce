// Entry of the colloids plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("colloids", "1.0.0", vedo::colloids::registerAll)
