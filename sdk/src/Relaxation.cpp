// Overlap relaxation before the run: generated or imported packings often
// start with overlaps that a real step would turn into explosive speeds. The
// bodies are pushed apart by their contact forces alone, with a damped
// descent that keeps no momentum against the force (a body's velocity is
// projected on its force and zeroed when they oppose: "quick-min"), moves no
// body by more than 1 % of its radius per step and turns none. Each body's
// own motion law makes the move, so fixed and prescribed bodies stay and a
// constrained platen slides only along its axis. Time does not advance; at
// the end the bodies get their initial velocities back and every contact
// starts afresh, as at t = 0 of an unrelaxed run.
#include "vedo/Simulation.hpp"

#include <algorithm>
#include <cmath>

namespace vedo {

namespace {
constexpr Scalar kMaxMove = 0.01; // of the body's radius, per relaxation step
}

const RelaxReport& Simulation::relax(std::uint64_t maxSteps, Scalar target) {
  relax_ = RelaxReport{};
  relax_.ran = true;
  relax_.target = target;
  // Initial velocities, by id (indices change at rebuilds).
  std::vector<Vec3> v0(idToIndex_.size(), Vec3::Zero()), w0(idToIndex_.size(), Vec3::Zero());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    v0[bodies.id[k]] = bodies.v[k];
    w0[bodies.id[k]] = bodies.w[k];
    bodies.v[k].setZero();
    bodies.w[k].setZero();
  }
  // Every overlap is measured (the watch threshold is half this limit), and
  // none stops the relaxation.
  const Scalar limit = maxOverlapRatio_;
  maxOverlapRatio_ = 0;
  computeImpacts();
  relax_.initialOverlap = worstOverlap_;
  MotionContext mc = motionContext();
  mc.fieldAcceleration.setZero(); // contact forces only: no fields, no external forces
  while (relax_.steps < maxSteps && worstOverlap_ > target) {
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if (bodies.invMass[k] == 0) continue;
      const Vec3& f = bodies.f[k];
      const Scalar fn = f.norm();
      Vec3& v = bodies.v[k];
      const Scalar p = v.dot(f);
      v = (p > 0 && fn > 0) ? Vec3(f * (p / (fn * fn))) : Vec3::Zero();
      // The law's half kick adds f/m dt/2 and the drift moves by v dt: each
      // half is kept within half the allowed move.
      const Scalar cap = 0.5 * kMaxMove * bodies.radius[k] / dt_;
      if (std::isfinite(cap)) {
        const Scalar kickSpeed = fn * bodies.invMass[k] * 0.5 * dt_;
        if (kickSpeed > cap) bodies.f[k] *= cap / kickSpeed;
        const Scalar speed = v.norm();
        if (speed > cap) v *= cap / speed;
      }
      bodies.t[k].setZero();
      bodies.w[k].setZero();
    }
    for (auto& m : motions) {
      if (m.bodies.empty() || !m.motion->respondsToForces()) continue;
      m.motion->kickDrift(mc, bodies, m.bodies.data(), m.bodies.size());
    }
    for (std::size_t k = 0; k < bodies.size(); ++k) bodies.w[k].setZero();
    ++relax_.steps;
    // A drift cannot carry a body further than the cap, so the health check
    // at a rebuild never sees a relaxation speed as a blow-up.
    refreshNeighbours(false);
    computeImpacts();
  }
  relax_.finalOverlap = worstOverlap_;
  maxOverlapRatio_ = limit;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    bodies.v[k] = v0[bodies.id[k]];
    bodies.w[k] = w0[bodies.id[k]];
  }
  // Contacts start afresh (tangential springs, bond flags made while pushing
  // apart are no history of the run), and the energy books start at zero.
  for (InteractionGroup& G : groups) {
    std::fill(G.state.begin(), G.state.end(), 0.0);
    std::fill(G.live.begin(), G.live.end(), std::uint8_t(0));
  }
  dissipated_ = 0;
  exchanged_ = 0;
  refreshNeighbours(true);
  computeImpacts();
  return relax_;
}

} // namespace vedo
