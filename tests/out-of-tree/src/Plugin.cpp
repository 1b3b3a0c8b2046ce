// The plugin's entry: one solver, "linear-viscous".
#include "vedo/Plugin.hpp"
#include "LinearViscous.hpp"

static void registerAll(vedo::Registrar& r) {
  r.addSolver(vedo::makeFactory<oot::LinearViscous, vedo::ImpactSolver>(
      "linear-viscous", "linear normal spring k and dashpot c (out-of-tree example)",
      oot::LinearViscous::specs()));
}

VEDO_PLUGIN("linear-viscous", "0.1.0", registerAll)
