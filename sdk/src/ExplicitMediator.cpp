#include "vedo/SimMediator.hpp"
#include "vedo/Simulation.hpp"
#include "vedo/ExplicitMediator.hpp"

namespace vedo {

void ExplicitMediator::run(Simulation& sim, RunObserver& obs) {
  if (sim.stepIndex() == 0) obs.sample(sim);
  while (sim.stepIndex() < sim.totalSteps()) {
    if (obs.stopRequested()) break;
    sim.step();
    if (sim.stepIndex() % sim.outputInterval() == 0 || sim.stepIndex() == sim.totalSteps())
      obs.sample(sim);
    obs.progress(sim);
  }
}

void registerExplicitMediator(Registrar& r) {
  r.addMediator(makeFactory<ExplicitMediator, SimMediator>(
      "explicit", "explicit DEM: the paper's round (impacts, fields, motion, contact refresh)", {}));
}

} // namespace vedo
