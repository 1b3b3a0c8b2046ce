#include "OneWaySpring.hpp"
#include "LawMath.hpp"

namespace vedo::laws {

ParamSpecs OneWaySpring::specs() {
  return {
      exclusiveMin(requiredScalar("k", "N/m", 0, kInf, "spring stiffness")),
      scalarParam("damping_ratio", "-", 0.0, 0, kInf,
                  "damping ratio of a dashpot along the normal (reduced mass)"),
  };
}

OneWaySpring::OneWaySpring(const Params& p)
    : k_(p.scalar("k")), c_(2 * p.scalar("damping_ratio") * std::sqrt(p.scalar("k"))) {}

void OneWaySpring::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                         Scalar* /*state*/, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar dt = ctx.dt;
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (!(delta > 0)) {
      c.force.setZero();
      continue;
    }
    const Scalar fel = k_ * delta;
    Scalar fn = fel;
    if (c_ != 0) {
      const Scalar vn = contactVelocity(v, w, c).dot(c.n);
      fn -= c_ * std::sqrt(1 / (invMass[c.i] + invMass[c.j])) * vn;
      if (fn < 0) fn = 0; // compression only: never pulls
      dissipated -= (fn - fel) * vn * dt;
    }
    c.force = fn * c.n;
    energy += 0.5 * k_ * delta * delta;
    if (fn != 0) ++active;
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::laws
