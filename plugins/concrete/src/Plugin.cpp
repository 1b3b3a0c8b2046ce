// The plugin's single entry point.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

static void registerAll(vedo::Registrar& r) {
  vedo::concrete::registerConcrete(r);
}

VEDO_PLUGIN("concrete", "1.0.0", registerAll)
