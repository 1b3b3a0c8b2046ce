#include "Registration.hpp"
#include "HertzMindlin.hpp"
#include "OneWaySpring.hpp"
#include "SpringDashpotFriction.hpp"
#include "TwoWaySpring.hpp"

namespace vedo::laws {

void registerContactLaws(Registrar& r) {
  r.addSolver(makeFactory<SpringDashpotFriction, ImpactSolver>(
      "spring-dashpot-friction",
      "linear spring-dashpot with tangential spring and Coulomb friction (the paper's ISwSDF)",
      SpringDashpotFriction::specs()));
  r.addSolver(makeFactory<HertzMindlin, ImpactSolver>(
      "hertz-mindlin",
      "Hertz-Mindlin with tangential history and Coulomb sliding (LIGGGHTS hertz tangential "
      "history)",
      HertzMindlin::specs()));
  r.addSolver(makeFactory<OneWaySpring, ImpactSolver>(
      "one-way-spring", "compression-only linear normal spring", OneWaySpring::specs()));
  r.addSolver(makeFactory<TwoWaySpring, ImpactSolver>(
      "two-way-spring", "bonded linear spring in tension and compression, optionally breaking",
      TwoWaySpring::specs()));
}

} // namespace vedo::laws
