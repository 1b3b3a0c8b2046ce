#include "TwoWaySpring.hpp"
#include "LawMath.hpp"

namespace vedo::laws {

ParamSpecs TwoWaySpring::specs() {
  return {
      exclusiveMin(requiredScalar("k", "N/m", 0, kInf, "bond stiffness")),
      scalarParam("damping_ratio", "-", 0.0, 0, kInf,
                  "damping ratio of a dashpot along the normal (reduced mass)"),
      exclusiveMin(scalarParam("max_tension", "N", kInf, 0, kInf,
                               "tensile spring force at which the bond breaks")),
  };
}

TwoWaySpring::TwoWaySpring(const Params& p)
    : k_(p.scalar("k")), c_(2 * p.scalar("damping_ratio") * std::sqrt(p.scalar("k"))),
      maxTension_(p.scalar("max_tension")) {}

void TwoWaySpring::onCreate(const InteractionContext&, const Contact& c, Scalar* state) const {
  state[0] = c.overlap;
  state[1] = 0;
}

void TwoWaySpring::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                         Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar dt = ctx.dt;
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    Scalar* s = state + std::size_t(c.slot) * 2;
    c.couple.setZero();
    c.force.setZero();
    if (s[1] != 0) continue; // broken bonds carry nothing until the kernel drops them
    const Scalar compression = c.overlap - s[0]; // d0 - d
    const Scalar fel = k_ * compression;
    const Scalar stored = 0.5 * k_ * compression * compression;
    if (-fel > maxTension_) {
      // The stored energy is lost with the bond; count it so the balance closes.
      s[1] = 1;
      dissipated += stored;
      continue;
    }
    Scalar fn = fel;
    if (c_ != 0) {
      const Scalar vn = contactVelocity(v, w, c).dot(c.n);
      const Scalar g = c_ * std::sqrt(1 / (invMass[c.i] + invMass[c.j]));
      fn -= g * vn;
      dissipated += g * vn * vn * dt;
    }
    c.force = fn * c.n;
    energy += stored;
    if (fn != 0) ++active;
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::laws
