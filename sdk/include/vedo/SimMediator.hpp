// The simulation procedure (the paper's SimMediator), replaceable by name:
// explicit DEM is the default; other procedures (Brownian dynamics, relaxation
// runs) are plugins. The host observes the run through RunObserver.
#pragma once

#include "vedo/Params.hpp"
#include <cstdint>

namespace vedo {

class Simulation;

class RunObserver {
public:
  virtual ~RunObserver() = default;
  virtual void sample(const Simulation&) {}   // an output step
  virtual void progress(const Simulation&) {} // after every step; throttle inside
  virtual bool stopRequested() const { return false; }
};

class SimMediator {
public:
  virtual ~SimMediator() = default;
  // Runs from the current state to the end time; samples at t0 if the run
  // starts there, and every output interval.
  virtual void run(Simulation& sim, RunObserver& obs) = 0;
};

} // namespace vedo
