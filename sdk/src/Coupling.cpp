// External loads per body (the coupling API): what a caller outside the
// kernel, e.g. a fluid solver, pushes into the bodies between steps. Kept by
// body id, so they follow a body through the kernel's re-sorting.
#include "vedo/Error.hpp"
#include "vedo/Simulation.hpp"

#include <algorithm>

namespace vedo {

void Simulation::setExternalLoad(BodyId id, const Vec3& force, const Vec3& torque) {
  const Index k = indexOf(id);
  if (k == kNoIndex) throw Error("external load: no body has id " + std::to_string(id));
  if (!force.allFinite() || !torque.allFinite())
    throw Error("external load on body " + std::to_string(id) +
                ": force and torque must be finite");
  if (extForce_.empty()) {
    BodyId maxId = 0;
    for (BodyId b : bodies.id) maxId = std::max(maxId, b);
    extForce_.assign(std::size_t(maxId) + 1, Vec3::Zero());
    extTorque_.assign(std::size_t(maxId) + 1, Vec3::Zero());
  }
  if (id >= extForce_.size()) { // a body added since the first load
    extForce_.resize(std::size_t(id) + 1, Vec3::Zero());
    extTorque_.resize(std::size_t(id) + 1, Vec3::Zero());
  }
  // The impacts of the current step already hold the old load: swap it for
  // the new one, so that the next half kick feels it.
  bodies.f[k] += force - extForce_[id];
  bodies.t[k] += torque - extTorque_[id];
  extForce_[id] = force;
  extTorque_[id] = torque;
}

Vec3 Simulation::externalForce(BodyId id) const {
  return id < extForce_.size() ? extForce_[id] : Vec3::Zero();
}

Vec3 Simulation::externalTorque(BodyId id) const {
  return id < extTorque_.size() ? extTorque_[id] : Vec3::Zero();
}

void Simulation::clearExternalLoads() {
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyId id = bodies.id[k];
    if (id >= extForce_.size()) continue;
    bodies.f[k] -= extForce_[id];
    bodies.t[k] -= extTorque_[id];
  }
  std::vector<Vec3>().swap(extForce_);
  std::vector<Vec3>().swap(extTorque_);
}

} // namespace vedo
