// The `constrained` motion law: one translational degree of freedom along the
// body's own axis (its local +z, which `axis:` in objects sets), driven by the
// impacts projected on that axis plus the model's constant external force and
// the fields; the spin about the axis is prescribed. A loading platen or a
// piston: it moves as the granular column under it lets it, never sideways,
// and never tilts. The fields and the external force arrive as the model's
// acceleration in MotionContext (resolved at assembly), so the law does not
// read them per body.
#include "vedo/BuiltinMotion.hpp"

namespace vedo {

namespace {

class Constrained final : public MotionLaw {
public:
  explicit Constrained(const Params& p) : spin_(p.scalar("spin")) {}
  Scalar kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                   std::size_t n) const override {
    const Scalar h = 0.5 * c.dt;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      const Vec3 axis = b.q[i] * Vec3::UnitZ();
      // Only the axial part survives: a velocity given off the axis, or a
      // round-off drift of it, is dropped here.
      const Scalar u = b.v[i].dot(axis) + axialAcceleration(c, b, i, axis) * h;
      b.v[i] = u * axis;
      b.x[i] += b.v[i] * c.dt;
      // Turning about its own axis leaves the axis where it is.
      b.w[i] = spin_ * axis;
      b.q[i] = integrateRotation(b.q[i], b.w[i], c.dt);
    }
    return 0;
  }
  Scalar kick(const MotionContext& c, BodyStore& b, const Index* ids,
              std::size_t n) const override {
    const Scalar h = 0.5 * c.dt;
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = ids[k];
      const Vec3 axis = b.q[i] * Vec3::UnitZ();
      b.v[i] = (b.v[i].dot(axis) + axialAcceleration(c, b, i, axis) * h) * axis;
      b.w[i] = spin_ * axis;
    }
    return 0;
  }

private:
  static Scalar axialAcceleration(const MotionContext& c, const BodyStore& b, Index i,
                                  const Vec3& axis) {
    return b.f[i].dot(axis) * b.invMass[i] + c.fieldAcceleration.dot(axis);
  }
  Scalar spin_;
};

} // namespace

void registerConstrainedMotion(Registrar& r) {
  r.addMotionLaw(makeFactory<Constrained, MotionLaw>(
      "constrained",
      "moves only along its own axis (local +z), driven by the impacts and fields projected on "
      "it plus a constant external force; spins at a prescribed rate about that axis (a loading "
      "platen, a piston)",
      {externalForceParam(),
       scalarParam("spin", "rad/s", 0.0, -1e6, 1e6, "angular velocity about its own axis")}));
}

} // namespace vedo
