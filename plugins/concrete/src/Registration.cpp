#include "Registration.hpp"
#include "BindingSpringDashpotFriction.hpp"
#include "Measurements.hpp"

namespace vedo::concrete {

void registerConcrete(Registrar& r) {
  r.addSolver(makeFactory<BindingSpringDashpotFriction, ImpactSolver>(
      "binding-spring-dashpot-friction",
      "the paper's ISwSDF plus a constant binding force that holds touching objects together "
      "until a pull above it separates them (self-compacting concrete, Section 5.2)",
      BindingSpringDashpotFriction::specs()));
  registerMeasurements(r);
}

} // namespace vedo::concrete
