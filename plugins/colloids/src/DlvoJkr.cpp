#include "DlvoJkr.hpp"
#include "DlvoMath.hpp"
#include "Jkr.hpp"
#include "vedo/Error.hpp"

#include <cmath>
#include <limits>

namespace vedo::colloids {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
} // namespace

ParamSpecs DlvoJkr::specs() {
  return {
      exclusiveMin(requiredScalar("hamaker", "J", 0, 1e-15,
                                  "Hamaker constant A of particle-medium-particle")),
      requiredScalar("zeta_potential", "V", -1, 1,
                     "surface (zeta) potential psi of both particles"),
      exclusiveMin(requiredScalar("ionic_strength", "mol/L", 0, 10,
                                  "ionic strength I of the 1:1 electrolyte")),
      exclusiveMin(scalarParam("temperature", "K", 298.15, 0, 1e4, "temperature T (Debye length)")),
      exclusiveMin(scalarParam("relative_permittivity", "-", 78.5, 0, 1e4,
                               "relative permittivity of the medium (water at 25 C: 78.5)")),
      exclusiveMin(
          requiredScalar("youngs_modulus", "Pa", 0, kInf, "Young's modulus E of the particles")),
      requiredScalar("poisson_ratio", "-", -1, 0.5, "Poisson's ratio nu of the particles"),
      exclusiveMin(requiredScalar("work_of_adhesion", "J/m^2", 0, 1e3, "JKR work of adhesion W")),
      exclusiveMin(scalarParam("cutoff_gap", "m", 4e-9, 0, 1e-6,
                               "gap h_c below which the JKR bridge replaces DLVO")),
      scalarParam("range", "m", 0, 0, 1e-3,
                  "influence range (largest gap with a force); 0: 6 Debye lengths"),
      scalarParam("damping", "-", 0, 0, 10,
                  "normal damping of the JKR contact, fraction of critical (2 sqrt(m* 2E*a))"),
  };
}

DlvoJkr::DlvoJkr(const Params& p)
    : A_(p.scalar("hamaker")), psi_(p.scalar("zeta_potential")),
      eps_(kEpsilon0 * p.scalar("relative_permittivity")), W_(p.scalar("work_of_adhesion")),
      hc_(p.scalar("cutoff_gap")), damping_(p.scalar("damping")) {
  kappa_ = 1 / dlvo::debyeLength(p.scalar("ionic_strength"), p.scalar("temperature"),
                                 p.scalar("relative_permittivity"));
  const Scalar E = p.scalar("youngs_modulus"), nu = p.scalar("poisson_ratio");
  eStar_ = E / (2 * (1 - nu * nu)); // both particles of the same material
  range_ = p.scalar("range") > 0 ? p.scalar("range") : 6 / kappa_;
  if (!(range_ > hc_))
    throw InputError(p.loc("range"), "dlvo-jkr: range (" + std::to_string(range_) +
                                         " m) must exceed cutoff_gap (" + std::to_string(hc_) +
                                         " m)");
}

void DlvoJkr::dlvo(Scalar h, Scalar R1, Scalar R2, Scalar& force, Scalar& energy) const {
  Scalar fv, uv, fe, ue;
  dlvo::vdw(h, R1, R2, A_, fv, uv);
  dlvo::edlEqual(h, R1 * R2 / (R1 + R2), psi_, kappa_, eps_, fe, ue);
  force = fv + fe;
  energy = uv + ue;
}

Scalar DlvoJkr::dlvoForce(Scalar h, Scalar R1, Scalar R2) const {
  Scalar f, u;
  dlvo(h, R1, R2, f, u);
  return f;
}

Scalar DlvoJkr::dlvoEnergy(Scalar h, Scalar R1, Scalar R2) const {
  Scalar f, u;
  dlvo(h, R1, R2, f, u);
  return u;
}

void DlvoJkr::onCreate(const InteractionContext& ctx, const Contact& c, Scalar* state) const {
  const Scalar* radius = ctx.bodies->radius.data();
  dlvo(range_, radius[c.i], radius[c.j], state[1], state[2]);
}

DlvoJkr::Eval DlvoJkr::evaluate(Scalar delta, Scalar R1, Scalar R2, Scalar& inContact) const {
  Scalar fr, ur;
  dlvo(range_, R1, R2, fr, ur);
  return evaluate(delta, R1, R2, inContact, fr, ur);
}

DlvoJkr::Eval DlvoJkr::evaluate(Scalar delta, Scalar R1, Scalar R2, Scalar& inContact, Scalar fr,
                                Scalar ur, Scalar aGuess) const {
  Eval e;
  const Scalar h = -delta;
  if (inContact == 0 && h >= range_) return e;
  const Scalar Rs = R1 * R2 / (R1 + R2);
  // Shifted DLVO: F - F(range), U - U(range) + (h - range) F(range).
  auto shifted = [&](Scalar g, Scalar& u) {
    Scalar f;
    dlvo(g, R1, R2, f, u);
    u += (g - range_) * fr - ur;
    return f - fr;
  };
  if (inContact == 0 && h >= hc_) {
    e.force = shifted(h, e.energy);
    return e;
  }
  Scalar uc = 0;
  const Scalar fc = shifted(hc_, uc);
  const Scalar f0 = -4.0 / 3.0 * kPi * W_ * Rs; // JKR at first touch (a = a0)
  const Jkr jkr(eStar_, W_, Rs);
  if (delta >= 0) inContact = 1;
  if (inContact != 0 && delta > jkr.minOverlap()) {
    const Scalar u0 = uc + fc * hc_ + 0.5 * (f0 - fc) * hc_; // bridge at h = 0
    e.a = jkr.contactRadius(delta, aGuess);
    e.force = jkr.force(e.a);
    e.energy = u0 + jkr.energy(e.a) - jkr.energy(jkr.a0());
    return e;
  }
  inContact = 0; // the neck broke, or the gap is in the bridge
  if (h >= hc_) {
    e.force = shifted(h, e.energy);
    return e;
  }
  const Scalar s = hc_ - h;
  e.force = fc + (f0 - fc) * s / hc_;
  e.energy = uc + fc * s + 0.5 * (f0 - fc) * s * s / hc_;
  return e;
}

void DlvoJkr::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n, Scalar* state,
                    SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Scalar* radius = b.radius.data();
  const Scalar* invMass = b.invMass.data();
  const Vec3* v = b.v.data();
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    Scalar* st = state + std::size_t(c.slot) * 4;
    Scalar& flag = st[0];
    const Scalar before = flag;
    const Scalar R1 = radius[c.i], R2 = radius[c.j];
    Eval e = evaluate(c.overlap, R1, R2, flag, st[1], st[2], st[3]);
    st[3] = e.a;
    if (before != 0 && flag == 0) {
      // Neck broke: the energy stored in the neck beyond the bridge's is lost.
      Scalar reattach = 1;
      const Jkr jkr(eStar_, W_, R1 * R2 / (R1 + R2));
      const Eval neck = evaluate(jkr.minOverlap() * (1 - 1e-12), R1, R2, reattach, st[1], st[2]);
      dissipated += neck.energy - e.energy;
    }
    Scalar fn = e.force;
    if (e.a > 0 && damping_ > 0) {
      const Scalar imSum = invMass[c.i] + invMass[c.j];
      if (imSum > 0) {
        // Jkr::stiffness (the Hertzian 2 E* a), without building a Jkr.
        const Scalar cn = 2 * damping_ * std::sqrt(2 * eStar_ * e.a / imSum);
        const Scalar vn = (v[c.i] - v[c.j]).dot(c.n); // > 0: separating
        fn -= cn * vn;
        dissipated += cn * vn * vn * ctx.dt;
      }
    }
    c.force = fn * c.n;
    c.couple.setZero();
    energy += e.energy;
    if (fn != 0) ++active;
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::colloids
