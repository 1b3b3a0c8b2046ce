// The "shaker" motion law: a sieve shaker's motion, each axis a sine of its
// own amplitude, frequency and phase,
//   x_a(t) = x0_a + A_a (sin(2 pi f_a t + phi_a) - sin(phi_a)),
// so that a horizontal circle (phases 0 and pi/2) can be combined with a
// vertical throw of another frequency. The kernel's `prescribed` law moves
// all three axes in phase, i.e. along a line. Like `prescribed`, forces do
// not affect the body and it keeps its orientation.
#pragma once

#include "vedo/MotionLaw.hpp"

namespace vedo::poly {

class Shaker : public MotionLaw {
public:
  explicit Shaker(const Params& p);
  static ParamSpecs specs();
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override;
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* ids, std::size_t n) const override;
  // Displacement from x0 and velocity at time t.
  void at(Scalar t, Vec3& dx, Vec3& v) const;

private:
  Vec3 a_, f_, phase_;
};

} // namespace vedo::poly
