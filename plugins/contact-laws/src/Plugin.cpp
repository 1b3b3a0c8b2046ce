// The plugin's single entry point.
#include "vedo/Plugin.hpp"
#include "Registration.hpp"

static void registerAll(vedo::Registrar& r) {
  vedo::laws::registerContactLaws(r);
}

VEDO_PLUGIN("contact-laws", "1.0.0", registerAll)
