// The default simulation procedure: explicit time stepping, output every
// interval, stop on request.
#pragma once

#include "vedo/Registry.hpp"
#include "vedo/SimMediator.hpp"

namespace vedo {

class ExplicitMediator : public SimMediator {
public:
  explicit ExplicitMediator(const Params&) {}
  void run(Simulation& sim, RunObserver& obs) override;
};

void registerExplicitMediator(Registrar& r);

} // namespace vedo
