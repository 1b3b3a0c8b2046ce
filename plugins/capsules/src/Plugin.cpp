// Entry of the capsules plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("capsules", "1.0.0", vedo::capsules::registerAll)
