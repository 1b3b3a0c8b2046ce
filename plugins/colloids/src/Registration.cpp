#include "Registration.hpp"
#include "Brownian.hpp"
#include "DlvoJkr.hpp"
#include "Langevin.hpp"
#include "Measurements.hpp"

namespace vedo::colloids {

void registerAll(Registrar& r) {
  r.addMotionLaw(makeFactory<Langevin, MotionLaw>(
      "langevin",
      "Langevin dynamics in a viscous medium: Stokes drag 6 pi mu a (rotation 8 pi mu a^3) and "
      "a fluctuation-dissipation random force, GJF integrator (stable for any dt m/zeta)",
      Langevin::specs()));
  r.addMotionLaw(makeFactory<Brownian, MotionLaw>(
      "brownian",
      "overdamped Brownian dynamics x += F/zeta dt + sqrt(2 kT dt/zeta) N(0,1), for dt >> "
      "m/zeta; velocity output is the drift velocity",
      Brownian::specs()));
  // No detector: the spheres plugin's sphere-sphere detector commits every pair
  // with a gap below the solver's maxGap() (the influence range), and the
  // registry allows one detector per shape pair.
  r.addSolver(makeFactory<DlvoJkr, ImpactSolver>(
      "dlvo-jkr",
      "colloidal DLVO (exact Hamaker sphere-sphere van der Waals + constant-potential double "
      "layer) beyond a cut-off gap, JKR adhesive elastic contact at touch",
      DlvoJkr::specs()));
  registerMeasurements(r);
}

} // namespace vedo::colloids
