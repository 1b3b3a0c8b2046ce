// The kernel's own motion laws: velocity Verlet for free bodies, fixed bodies,
// and prescribed motion (constrained motion is in ConstrainedMotion.cpp). They are registered
// through the same registry as plugin laws (registerBuiltins), so they have no special status.
#include "vedo/BuiltinMotion.hpp"

#include <algorithm>
#include <cmath>

namespace vedo {

namespace {

class Mobile final : public MotionLaw {
public:
  explicit Mobile(const Params&) {}
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    const Scalar h = 0.5 * c.dt;
    const Vec3 g = c.fieldAcceleration;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      b.v[i] += (b.f[i] * b.invMass[i] + g) * h;
      b.w[i] += angularAcceleration(b.q[i], b.w[i], b.t[i], b.inertia[i], b.invInertia[i]) * h;
      b.x[i] += b.v[i] * c.dt;
      b.q[i] = integrateRotation(b.q[i], b.w[i], c.dt);
    }
    return 0;
  }
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* ids,
              std::size_t n) const override {
    const Scalar h = 0.5 * c.dt;
    const Vec3 g = c.fieldAcceleration;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      b.v[i] += (b.f[i] * b.invMass[i] + g) * h;
      b.w[i] += angularAcceleration(b.q[i], b.w[i], b.t[i], b.inertia[i], b.invInertia[i]) * h;
    }
    return 0;
  }
  // One pass instead of two: the same two half kicks (in the same order, so
  // bit-identical), then the drift. Halves the memory traffic of motion.
  Scalar kickKickDrift(const MotionContext& prev, const MotionContext& c, BodyStore& b,
                       const Index* ids, std::size_t n) const override {
    const Scalar h0 = 0.5 * prev.dt, h = 0.5 * c.dt;
    const Vec3 g0 = prev.fieldAcceleration, g = c.fieldAcceleration;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      const Vec3 a = b.f[i] * b.invMass[i];
      Vec3 v = b.v[i] + (a + g0) * h0;
      v += (a + g) * h;
      const Vec3 alpha = angularAcceleration(b.q[i], b.w[i], b.t[i], b.inertia[i], b.invInertia[i]);
      Vec3 w = b.w[i] + alpha * h0;
      // Euler's equations depend on w, so the second half uses the new w.
      w += angularAcceleration(b.q[i], w, b.t[i], b.inertia[i], b.invInertia[i]) * h;
      b.v[i] = v;
      b.w[i] = w;
      b.x[i] += v * c.dt;
      b.q[i] = integrateRotation(b.q[i], w, c.dt);
    }
    return 0;
  }
};

class Fixed final : public MotionLaw {
public:
  explicit Fixed(const Params&) {}
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext&, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    for (std::size_t k = 0; k < n; ++k) {
      b.v[ids[k]].setZero();
      b.w[ids[k]].setZero();
    }
    return 0;
  }
  Scalar kick(const MotionContext&, BodyStore&, const Index*, std::size_t) const override {
    return 0;
  }
};

// x(t) = x0 + v s + A (sin(2 pi f s + phase) - sin(phase)), s = t - start
// once t passes start (at rest before: a gate that opens after the fill has
// settled); constant angular velocity from start on.
class Prescribed final : public MotionLaw {
public:
  explicit Prescribed(const Params& p)
      : v_(p.vector("velocity")), w_(p.vector("angular_velocity")), a_(p.vector("amplitude")),
        f_(p.scalar("frequency")), phase_(p.scalar("phase")), start_(p.scalar("start")) {}
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    const Scalar s1 = c.t + c.dt - start_;
    const Scalar work = kinematicWork(b, ids, n, 0.5 * c.dt);
    if (!(s1 > 0)) {
      for (std::size_t k = 0; k < n; ++k) {
        b.v[ids[k]].setZero();
        b.w[ids[k]].setZero();
      }
      return work;
    }
    // The part of this step after start (all of it once started).
    const Scalar turn = std::min(c.dt, s1);
    const Scalar om = 2 * M_PI * f_;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      b.x[i] = b.x0[i] + v_ * s1 + a_ * (std::sin(om * s1 + phase_) - std::sin(phase_));
      b.v[i] = v_ + a_ * om * std::cos(om * s1 + phase_);
      b.w[i] = w_;
      b.q[i] = integrateRotation(b.q[i], w_, turn);
    }
    return work;
  }
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* ids,
              std::size_t n) const override {
    return kinematicWork(b, ids, n, 0.5 * c.dt);
  }

private:
  Vec3 v_, w_, a_;
  Scalar f_, phase_, start_;
};

// A wall that stays where it is while its surface moves: a conveyor belt
// (velocity along the surface) or a roller turning in place (angular velocity
// about its own centre). Contact laws see the material velocity
// v + w x r at the contact point; the pose never changes, so the geometry
// and the neighbour lists stay as they are.
class SurfaceVelocity final : public MotionLaw {
public:
  explicit SurfaceVelocity(const Params& p)
      : v_(p.vector("velocity")), w_(p.vector("angular_velocity")) {}
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    const Scalar work = kinematicWork(b, ids, n, 0.5 * c.dt);
    for (std::size_t k = 0; k < n; ++k) {
      b.v[ids[k]] = v_;
      b.w[ids[k]] = w_;
    }
    return work;
  }
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* ids,
              std::size_t n) const override {
    return kinematicWork(b, ids, n, 0.5 * c.dt);
  }

private:
  Vec3 v_, w_;
};

} // namespace

ParamSpec externalForceParam() {
  return vectorParam(kExternalForce, "N", Vec3::Zero(),
                     "constant force on each body of the model, world frame");
}

void registerBuiltinMotion(Registrar& r) {
  r.addMotionLaw(makeFactory<Mobile, MotionLaw>(
      "mobile", "free rigid body: velocity Verlet with unit-quaternion rotation",
      {externalForceParam()}));
  r.addMotionLaw(makeFactory<Fixed, MotionLaw>("fixed", "does not move", {}));
  r.addMotionLaw(makeFactory<Prescribed, MotionLaw>(
      "prescribed",
      "moves as x0 + v s + A (sin(2 pi f s + phase) - sin(phase)), s = t - start, and spins at "
      "a constant rate from start on (at rest before); forces do not affect it",
      {vectorParam("velocity", "m/s", Vec3::Zero(), "constant velocity v"),
       vectorParam("angular_velocity", "rad/s", Vec3::Zero(), "constant angular velocity"),
       vectorParam("amplitude", "m", Vec3::Zero(), "shaking amplitude A"),
       scalarParam("frequency", "Hz", 0.0, 0.0, 1e9, "shaking frequency f"),
       scalarParam("phase", "rad", 0.0, -1e3, 1e3, "shaking phase"),
       scalarParam("start", "s", 0.0, 0.0, 1e12,
                   "time the motion starts (a gate opening after the fill settles)")}));
  r.addMotionLaw(makeFactory<SurfaceVelocity, MotionLaw>(
      "surface_velocity",
      "stays in place while its surface moves at v + w x r (r from the body's centre): a "
      "conveyor belt (v along the surface) or a roller turning in place; forces do not affect it",
      {vectorParam("velocity", "m/s", Vec3::Zero(), "surface velocity v (along the surface)"),
       vectorParam("angular_velocity", "rad/s", Vec3::Zero(),
                   "surface spin w about the body's centre")}));
  registerConstrainedMotion(r);
}

} // namespace vedo
