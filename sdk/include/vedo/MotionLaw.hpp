// How a body moves under the impacts on it: the motion half of the paper's
// DiscreteObject, made independent of the shape so that any shape can be
// mobile, fixed, prescribed or Brownian. One instance serves every body of a
// DOModel; the kernel calls it once per step per half step with the span of
// its bodies (batch dispatch, never per body).
#pragma once

#include "vedo/Bodies.hpp"
#include "vedo/Params.hpp"
#include <cstdint>

namespace vedo {

struct MotionContext {
  Scalar t = 0;      // time at the start of the step
  Scalar dt = 0;
  std::uint64_t step = 0; // index of the step being taken (0-based)
  Vec3 fieldAcceleration = Vec3::Zero(); // sum of uniform fields (gravity, centrifugal)
  std::uint64_t seed = 0; // run seed, for stochastic laws
};

class MotionLaw {
public:
  virtual ~MotionLaw() = default;
  // Whether bodies under this law have finite mass and respond to forces.
  virtual bool respondsToForces() const { return true; }
  // First half of velocity Verlet: half kick with the old impacts, then drift.
  virtual void kickDrift(const MotionContext& c, BodyStore& b, const Index* bodies,
                         std::size_t n) = 0;
  // Second half: half kick with the new impacts.
  virtual void kick(const MotionContext& c, BodyStore& b, const Index* bodies, std::size_t n) = 0;
  // Energy this law puts in or takes out that the contacts do not see
  // (drag, thermostat), accumulated by the law itself; J.
  virtual Scalar exchangedEnergy() const { return 0; }
  // Random-number or other internal state for checkpoints.
  virtual std::vector<std::uint64_t> saveState() const { return {}; }
  virtual void restoreState(const std::vector<std::uint64_t>&) {}
};

} // namespace vedo
