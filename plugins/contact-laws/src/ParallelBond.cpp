#include "ParallelBond.hpp"
#include "LawMath.hpp"
#include "vedo/law/EnergyTally.hpp"
#include "vedo/law/History.hpp"

#include <algorithm>

namespace vedo::laws {

ParamSpecs ParallelBond::specs() {
  return {
      exclusiveMin(requiredScalar("normal_stiffness", "Pa/m", 0, kInf,
                                  "k_n: normal stiffness per bond area")),
      exclusiveMin(
          requiredScalar("shear_stiffness", "Pa/m", 0, kInf, "k_s: shear stiffness per bond area")),
      exclusiveMin(scalarParam("radius_multiplier", "-", 1.0, 0, kInf,
                               "lambda: the bond radius over the smaller body's radius")),
      exclusiveMin(scalarParam("tensile_strength", "Pa", kInf, 0, kInf,
                               "sigma_c: largest tensile stress before the bond breaks")),
      exclusiveMin(scalarParam("shear_strength", "Pa", kInf, 0, kInf,
                               "tau_c: largest shear stress before the bond breaks")),
  };
}

ParallelBond::ParallelBond(const Params& p)
    : lambda_(p.scalar("radius_multiplier")), kn_(p.scalar("normal_stiffness")),
      ks_(p.scalar("shear_stiffness")), sigmaC_(p.scalar("tensile_strength")),
      tauC_(p.scalar("shear_strength")) {}

Scalar ParallelBond::maxGap() const {
  return kInf;
}

Scalar ParallelBond::bondRadius(Scalar ri, Scalar rj) const {
  return lambda_ * std::min(ri, rj);
}

void ParallelBond::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                         Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar dt = ctx.dt;
  law::EnergyTally tally;
  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    law::History h(state, c, StateSize);
    c.force.setZero();
    c.couple.setZero();
    if (h[Broken] != 0) continue; // nothing until the kernel drops it
    const Scalar rb = bondRadius(b.radius[c.i], b.radius[c.j]);
    const Scalar A = kPi * rb * rb, I = 0.25 * kPi * rb * rb * rb * rb, J = 2 * I;
    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(c.n);
    const Vec3 vt = vc - vn * c.n;
    Vec3 wr = w[c.i] - w[c.j];
    const Scalar wn = wr.dot(c.n);
    wr -= wn * c.n;
    // Shear force and bending moment follow the bond's rotating plane.
    Eigen::Map<Vec3> fs = h.vec3(FsX), mb = h.vec3(MbX);
    fs -= fs.dot(c.n) * c.n;
    mb -= mb.dot(c.n) * c.n;
    h[Fn] -= kn_ * A * vn * dt;
    fs -= ks_ * A * vt * dt;
    h[Mt] -= ks_ * J * wn * dt;
    mb -= kn_ * I * wr * dt;
    const Scalar sigma = -h[Fn] / A + mb.norm() * rb / I;
    const Scalar tau = fs.norm() / A + std::abs(h[Mt]) * rb / J;
    const Scalar stored = h[Fn] * h[Fn] / (2 * kn_ * A) + fs.squaredNorm() / (2 * ks_ * A) +
                          h[Mt] * h[Mt] / (2 * ks_ * J) + mb.squaredNorm() / (2 * kn_ * I);
    if (sigma > sigmaC_ || tau > tauC_) {
      // The stored energy is lost with the bond; booked so the balance closes.
      for (unsigned q = 0; q < Broken; ++q) h[q] = 0;
      h[Broken] = 1;
      tally.dissipated += stored;
      continue;
    }
    c.force = h[Fn] * c.n + fs;
    c.couple = h[Mt] * c.n + mb;
    tally.elastic += stored;
    ++tally.active;
  }
  tally.addTo(totals);
}

} // namespace vedo::laws
