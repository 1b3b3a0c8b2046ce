#include "Registration.hpp"
#include "HertzMindlin.hpp"
#include "OneWaySpring.hpp"
#include "ParallelBond.hpp"
#include "SpringDashpotFriction.hpp"
#include "TwoWaySpring.hpp"

namespace vedo::laws {

void registerContactLaws(Registrar& r) {
  r.addSolver(makeFactory<SpringDashpotFriction, ImpactSolver>(
      "spring-dashpot-friction",
      "linear spring-dashpot with tangential spring and Coulomb friction (the paper's ISwSDF), "
      "optional rolling resistance and cohesion",
      SpringDashpotFriction::specs()));
  r.addSolver(makeFactory<HertzMindlin, ImpactSolver>(
      "hertz-mindlin",
      "Hertz-Mindlin with tangential history and exact Coulomb sliding (tangential: liggghts for "
      "LIGGGHTS' hertz tangential history), optional rolling resistance and cohesion",
      HertzMindlin::specs()));
  r.addSolver(makeFactory<OneWaySpring, ImpactSolver>(
      "one-way-spring", "compression-only linear normal spring", OneWaySpring::specs()));
  r.addSolver(makeFactory<TwoWaySpring, ImpactSolver>(
      "two-way-spring", "bonded linear spring in tension and compression, optionally breaking",
      TwoWaySpring::specs()));
  r.addSolver(makeFactory<ParallelBond, ImpactSolver>(
      "parallel-bond",
      "bonded parallel bond (Potyondy & Cundall 2004): normal, shear, twisting and bending "
      "stiffness, breaking at a tensile or shear strength",
      ParallelBond::specs()));
}

} // namespace vedo::laws
