#include "SpringDashpotFriction.hpp"
#include "LawMath.hpp"
#include "vedo/LinearDamping.hpp"

namespace vedo::laws {

ParamSpecs SpringDashpotFriction::specs() {
  return {
      exclusiveMin(requiredScalar("kn", "N/m", 0, kInf, "normal spring stiffness")),
      exclusiveMin(scalarParam("restitution", "-", 1.0, 0, 1,
                               "normal restitution e; sets the normal damping (give this or "
                               "damping_ratio)")),
      scalarParam("damping_ratio", "-", 0.0, 0, kInf,
                  "normal damping ratio zeta (give this or restitution)"),
      textParam("damping_mass", "reduced", {"reduced", "mean"},
                "mass in the critical damping: reduced m* (e exact) or the mean of the two "
                "masses (original VEDO; a wall counts as the body's mass)"),
      scalarParam("kt", "N/m", 0.0, 0, kInf, "tangential spring stiffness; 0 = 2/7 kn"),
      scalarParam("tangential_damping_ratio", "-", 0.0, 0, kInf,
                  "tangential damping ratio; if not given, equal to the normal one"),
      scalarParam("friction", "-", 0.0, 0, kInf, "Coulomb friction coefficient mu"),
      textParam("no_tension", "false", {"true", "false"},
                "clamp the normal force at zero; off by default because clamping shortens "
                "the contact and raises the restitution above e"),
  };
}

SpringDashpotFriction::SpringDashpotFriction(const Params& p)
    : kn_(p.scalar("kn")), kt_(p.scalar("kt")), zetaN_(0), zetaT_(0), mu_(p.scalar("friction")),
      cn_(0), ct_(0), meanMass_(p.text("damping_mass") == "mean"),
      noTension_(p.text("no_tension") == "true") {
  const DampingRatios z = dampingRatios(p);
  zetaN_ = z.normal;
  zetaT_ = z.tangential;
  if (kt_ == 0) kt_ = 2.0 / 7.0 * kn_;
  cn_ = 2 * zetaN_ * std::sqrt(kn_);
  ct_ = 2 * zetaT_ * std::sqrt(kt_);
}

void SpringDashpotFriction::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                                  Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar* mass = b.mass.data();
  const Scalar dt = ctx.dt;
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;

  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    Eigen::Map<Vec3> xi(state + std::size_t(c.slot) * 3);
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (!(delta > 0)) {
      c.force.setZero();
      xi.setZero();
      continue;
    }
    const Scalar imi = invMass[c.i], imj = invMass[c.j];
    Scalar m;
    if (!meanMass_)
      m = 1 / (imi + imj);
    else if (imj == 0)
      m = mass[c.i];
    else if (imi == 0)
      m = mass[c.j];
    else
      m = 0.5 * (mass[c.i] + mass[c.j]);
    const Scalar sqm = std::sqrt(m);
    const Scalar gn = cn_ * sqm, gt = ct_ * sqm;

    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(c.n);
    const Vec3 vt = vc - vn * c.n;

    const Scalar fel = kn_ * delta;
    Scalar fn = fel - gn * vn;
    if (noTension_ && fn < 0) fn = 0;
    dissipated -= (fn - fel) * vn * dt;

    // Incremental elastic displacement, kept in the current tangent plane.
    xi += vt * dt;
    xi -= xi.dot(c.n) * c.n;
    Vec3 ft = -kt_ * xi - gt * vt;
    const Scalar cap = mu_ * std::abs(fn);
    const Scalar ft2 = ft.squaredNorm();
    if (ft2 > cap * cap) {
      // Sliding: the total tangential force sits on the cone and the spring
      // holds exactly that force; the rest of the displacement is slip.
      ft *= cap / std::sqrt(ft2);
      const Vec3 xiNew = ft * (-1 / kt_);
      dissipated += cap * (xi - xiNew).norm();
      xi = xiNew;
    } else {
      dissipated += gt * vt.squaredNorm() * dt;
    }

    c.force = fn * c.n + ft;
    energy += 0.5 * kn_ * delta * delta + 0.5 * kt_ * xi.squaredNorm();
    if (c.force.squaredNorm() != 0) ++active;
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::laws
