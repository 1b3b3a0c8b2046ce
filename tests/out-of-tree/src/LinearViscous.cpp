#include "LinearViscous.hpp"

#include <limits>

namespace oot {

using vedo::Scalar;

vedo::ParamSpecs LinearViscous::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  vedo::ParamSpec k = vedo::requiredScalar("k", "N/m", 0, inf, "normal spring stiffness");
  k.minExclusive = true; // a zero spring lets bodies pass through each other
  return {k, vedo::scalarParam("c", "N*s/m", 0.0, 0, inf, "normal dashpot coefficient")};
}

LinearViscous::LinearViscous(const vedo::Params& p) : k_(p.scalar("k")), c_(p.scalar("c")) {}

void LinearViscous::solve(const vedo::InteractionContext& ctx, vedo::Contact* contacts,
                          std::size_t n, Scalar* /*state*/, vedo::SolveTotals& totals) const {
  const vedo::BodyStore& b = *ctx.bodies;
  Scalar elastic = 0, dissipated = 0;
  std::uint64_t active = 0;
  for (std::size_t m = 0; m < n; ++m) {
    vedo::Contact& c = contacts[m];
    c.couple.setZero();
    if (!(c.overlap > 0)) {
      c.force.setZero();
      continue;
    }
    const vedo::Vec3 vi = b.v[c.i] + b.w[c.i].cross(c.ri);
    const vedo::Vec3 vj = b.v[c.j] + b.w[c.j].cross(c.rj);
    const Scalar vn = (vi - vj).dot(c.n);
    c.force = (k_ * c.overlap - c_ * vn) * c.n;
    elastic += 0.5 * k_ * c.overlap * c.overlap;
    dissipated += c_ * vn * vn * ctx.dt;
    ++active;
  }
  totals.elasticEnergy += elastic;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace oot
