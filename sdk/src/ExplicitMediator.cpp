#include "vedo/ExplicitMediator.hpp"
#include "vedo/SimMediator.hpp"
#include "vedo/Simulation.hpp"

#include <algorithm>

namespace vedo {

void ExplicitMediator::run(Simulation& sim, RunObserver& obs) {
  if (sim.stepIndex() == 0) obs.sample(sim);
  // Steps run in batches up to the next output (at most 64 at a time, so that
  // progress and Ctrl-C stay responsive); inside a batch the motion passes
  // are fused.
  while (sim.stepIndex() < sim.totalSteps()) {
    if (obs.stopRequested()) break;
    const std::uint64_t s = sim.stepIndex(), every = sim.outputInterval();
    const std::uint64_t nextOut = std::min(sim.totalSteps(), (s / every + 1) * every);
    sim.advance(std::min<std::uint64_t>(64, nextOut - s));
    if (sim.isOutputStep()) obs.sample(sim);
    obs.progress(sim);
  }
}

void registerExplicitMediator(Registrar& r) {
  r.addMediator(makeFactory<ExplicitMediator, SimMediator>(
      "explicit", "explicit DEM: the paper's round (impacts, fields, motion, contact refresh)",
      {}));
}

} // namespace vedo
