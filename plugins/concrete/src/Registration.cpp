#include "Registration.hpp"
#include "BindingSpringDashpotFriction.hpp"

namespace vedo::concrete {

void registerConcrete(Registrar& r) {
  r.addSolver(makeFactory<BindingSpringDashpotFriction, ImpactSolver>(
      "binding-spring-dashpot-friction",
      "the paper's ISwSDF plus a constant binding force that holds touching objects together "
      "until a pull above it separates them (self-compacting concrete, Section 5.2)",
      BindingSpringDashpotFriction::specs()));
}

} // namespace vedo::concrete
