// A plugin whose registration fails half-way: the name registered before the
// throw must not reach the host's registry.
#include "FaultLaws.hpp"
#include "vedo/Plugin.hpp"

#include <stdexcept>

static void registerAll(vedo::Registrar& r) {
  r.addSolver(vedo::faults::nullLaw("throws-law"));
  throw std::runtime_error("deliberate failure");
}

VEDO_PLUGIN("throws", "1.0.0", registerAll)
