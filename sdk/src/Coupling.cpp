// External loads per body (the coupling API): what a caller outside the
// kernel, e.g. a fluid solver, pushes into the bodies between steps. They
// live in the BodyStore (fExt, tExt), so they follow the bodies through the
// kernel's re-sorting and removals.
#include "vedo/Error.hpp"
#include "vedo/Simulation.hpp"

namespace vedo {

void Simulation::setExternalLoad(BodyId id, const Vec3& force, const Vec3& torque) {
  const Index k = indexOf(id);
  if (k == kNoIndex || k >= bodies.size() || bodies.id[k] != id)
    throw Error("external load: no body has id " + std::to_string(id));
  if (!force.allFinite() || !torque.allFinite())
    throw Error("external load on body " + std::to_string(id) +
                ": force and torque must be finite");
  if (bodies.fExt.size() != bodies.size()) { // the first load, or bodies added since
    bodies.fExt.resize(bodies.size(), Vec3::Zero());
    bodies.tExt.resize(bodies.size(), Vec3::Zero());
  }
  // The impacts of the current step already hold the old load: swap it for
  // the new one, so that the next half kick feels it.
  bodies.f[k] += force - bodies.fExt[k];
  bodies.t[k] += torque - bodies.tExt[k];
  bodies.fExt[k] = force;
  bodies.tExt[k] = torque;
}

Vec3 Simulation::externalForce(BodyId id) const {
  const Index k = indexOf(id);
  return k < bodies.fExt.size() ? bodies.fExt[k] : Vec3::Zero();
}

Vec3 Simulation::externalTorque(BodyId id) const {
  const Index k = indexOf(id);
  return k < bodies.tExt.size() ? bodies.tExt[k] : Vec3::Zero();
}

void Simulation::clearExternalLoads() {
  for (std::size_t k = 0; k < bodies.fExt.size() && k < bodies.size(); ++k) {
    bodies.f[k] -= bodies.fExt[k];
    bodies.t[k] -= bodies.tExt[k];
  }
  std::vector<Vec3>().swap(bodies.fExt);
  std::vector<Vec3>().swap(bodies.tExt);
}

} // namespace vedo
