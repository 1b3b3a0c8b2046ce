// Entry of the meshes plugin: the one exported symbol.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

VEDO_PLUGIN("meshes", "1.0.0", vedo::meshes::registerAll)
