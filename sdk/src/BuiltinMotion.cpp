// The kernel's own motion laws: velocity Verlet for free bodies, fixed bodies,
// and prescribed motion. They are registered through the same registry as
// plugin laws (registerBuiltins), so they have no special status.
#include "vedo/BuiltinMotion.hpp"

#include <cmath>

namespace vedo {

Quat integrateRotation(const Quat& q, const Vec3& w, Scalar dt) {
  const Scalar th2 = w.squaredNorm() * dt * dt;
  if (th2 == 0) return q;
  Quat dq;
  if (th2 < 1e-6) {
    // exp of the rotation vector by its series: no trigonometry on the hot path.
    const Scalar c = 1 - th2 / 8, s = 0.5 - th2 / 48;
    dq = Quat(c, s * w.x() * dt, s * w.y() * dt, s * w.z() * dt);
  } else {
    const Scalar th = std::sqrt(th2);
    dq = Quat(Eigen::AngleAxis<Scalar>(th, w * dt / th));
  }
  Quat out = dq * q;
  out.normalize();
  return out;
}

Vec3 angularAcceleration(const Quat& q, const Vec3& w, const Vec3& torque, const Vec3& inertia,
                         const Vec3& invInertia) {
  if (inertia.x() == inertia.y() && inertia.y() == inertia.z()) return invInertia.cwiseProduct(torque);
  // Euler's equations in the body frame, where the inertia is diagonal.
  const Vec3 wb = q.conjugate() * w;
  const Vec3 tb = q.conjugate() * torque;
  const Vec3 ab = invInertia.cwiseProduct(tb - wb.cross(inertia.cwiseProduct(wb)));
  return q * ab;
}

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

// x(t) = x0 + v t + A sin(2 pi f t + phase); constant angular velocity.
class Prescribed final : public MotionLaw {
public:
  explicit Prescribed(const Params& p)
      : v_(p.vector("velocity")), w_(p.vector("angular_velocity")), a_(p.vector("amplitude")),
        f_(p.scalar("frequency")), phase_(p.scalar("phase")) {}
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    const Scalar t1 = c.t + c.dt;
    const Scalar om = 2 * M_PI * f_;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      b.x[i] = b.x0[i] + v_ * t1 + a_ * (std::sin(om * t1 + phase_) - std::sin(phase_));
      b.v[i] = v_ + a_ * om * std::cos(om * t1 + phase_);
      b.w[i] = w_;
      b.q[i] = integrateRotation(b.q[i], w_, c.dt);
    }
    return 0;
  }
  Scalar kick(const MotionContext&, BodyStore&, const Index*, std::size_t) const override {
    return 0;
  }

private:
  Vec3 v_, w_, a_;
  Scalar f_, phase_;
};

} // namespace

void registerBuiltinMotion(Registrar& r) {
  r.addMotionLaw(makeFactory<Mobile, MotionLaw>(
      "mobile", "free rigid body: velocity Verlet with unit-quaternion rotation", {}));
  r.addMotionLaw(makeFactory<Fixed, MotionLaw>("fixed", "does not move", {}));
  r.addMotionLaw(makeFactory<Prescribed, MotionLaw>(
      "prescribed",
      "moves as x0 + v t + A (sin(2 pi f t + phase) - sin(phase)), spins at a constant rate; "
      "forces do not affect it",
      {vectorParam("velocity", "m/s", Vec3::Zero(), "constant velocity v"),
       vectorParam("angular_velocity", "rad/s", Vec3::Zero(), "constant angular velocity"),
       vectorParam("amplitude", "m", Vec3::Zero(), "shaking amplitude A"),
       scalarParam("frequency", "Hz", 0.0, 0.0, 1e9, "shaking frequency f"),
       scalarParam("phase", "rad", 0.0, -1e3, 1e3, "shaking phase")}));
}

} // namespace vedo
