// How a body moves under the impacts on it: the motion half of the paper's
// DiscreteObject, made independent of the shape so that any shape can be
// mobile, fixed, prescribed or Brownian. One instance serves every body of a
// DOModel; the kernel calls it once per step per half step with spans of its
// bodies (batch dispatch, never per body). Spans handed to different threads
// are disjoint, so a law may be called concurrently: it must not write shared
// members; what it exchanges with the system it returns.
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Params.hpp"
#include <cstdint>

namespace vedo {

struct MotionContext {
  Scalar t = 0; // time at the start of the step
  Scalar dt = 0;
  std::uint64_t step = 0;                // index of the step being taken (0-based)
  Vec3 fieldAcceleration = Vec3::Zero(); // sum of uniform fields (gravity, centrifugal)
  std::uint64_t seed = 0;                // run seed, for stochastic laws
};

class MotionLaw {
public:
  virtual ~MotionLaw() = default;
  // Whether bodies under this law have finite mass and respond to forces.
  virtual bool respondsToForces() const { return true; }
  // First half of velocity Verlet: half kick with the old impacts, then drift.
  // Returns the work done on the bodies by the law's own forces (drag,
  // random forces) during this half step, J; 0 for a plain integrator.
  virtual Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* bodies,
                           std::size_t n) const = 0;
  // Second half: half kick with the new impacts. Returns as kickDrift.
  virtual Scalar kick(const MotionContext& c, BodyStore& b, const Index* bodies,
                      std::size_t n) const = 0;
  // The second half of one step followed by the first half of the next, when
  // nobody looks at the state in between. A law may override it with a
  // single pass over memory that performs exactly the same operations (so
  // results are bit-identical); `c` describes the step being started.
  virtual Scalar kickKickDrift(const MotionContext& prev, const MotionContext& c, BodyStore& b,
                               const Index* bodies, std::size_t n) const {
    const Scalar e = kick(prev, b, bodies, n);
    return e + kickDrift(c, b, bodies, n);
  }
  // Random-number or other internal state for checkpoints.
  virtual std::vector<std::uint64_t> saveState() const { return {}; }
  virtual void restoreState(const std::vector<std::uint64_t>&) {}
};

// What bodies under a kinematic law (one forces do not affect: a moving wall,
// a belt, a shaker) give to what touches them in half a step h: the impacts
// on such a body are the reactions of the forces it exerts, so the work is
// -(f . v + t . w) h. A kinematic law returns this from kickDrift before it
// sets the new velocities (the impacts and velocities of the step before)
// and from kick (the new ones): the trapezoidal rule over the step, so that
// the energy balance closes when walls move.
inline Scalar kinematicWork(const BodyStore& b, const Index* ids, std::size_t n, Scalar h) {
  Scalar p = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = ids[k];
    p += b.f[i].dot(b.v[i]) + b.t[i].dot(b.w[i]);
  }
  return -p * h;
}

} // namespace vedo
