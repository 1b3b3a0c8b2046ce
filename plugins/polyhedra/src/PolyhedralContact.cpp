#include "PolyhedralContact.hpp"

#include <cmath>
#include <limits>

namespace vedo::poly {

ParamSpecs PolyhedralContact::specs() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec kn = requiredScalar("kn", "N/m", 0, inf, "normal stiffness per contact point");
  kn.minExclusive = true;
  ParamSpec e = scalarParam("restitution", "-", 0.5, 0, 1, "normal coefficient of restitution");
  e.minExclusive = true;
  return {kn, e, scalarParam("friction", "-", 0.5, 0, 100, "Coulomb friction coefficient"),
          scalarParam("kt_ratio", "-", 2.0 / 7.0, 0, 100, "tangential / normal stiffness")};
}

PolyhedralContact::PolyhedralContact(const Params& p)
    : kn_(p.scalar("kn")), kt_(p.scalar("kt_ratio") * p.scalar("kn")), mu_(p.scalar("friction")) {
  const Scalar le = std::log(p.scalar("restitution"));
  zeta_ = -le / std::sqrt(M_PI * M_PI + le * le);
}

void PolyhedralContact::solve(const InteractionContext& ctx, Contact* c, std::size_t n,
                              Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Scalar dt = ctx.dt;
  for (std::size_t first = 0; first < n;) {
    // The points of one pair are consecutive; the dashpot is shared among
    // them so that the pair, not each point, has damping ratio zeta.
    std::size_t last = first + 1;
    while (last < n && c[last].pair == c[first].pair) ++last;
    const Index i = c[first].i, j = c[first].j;
    const Scalar invM = b.invMass[i] + b.invMass[j];
    const Scalar mEff = invM > 0 ? 1 / invM : 0;
    const Scalar np = Scalar(last - first);
    const Scalar cn = 2 * zeta_ * std::sqrt(np * kn_ * mEff) / np;
    const Scalar ct = cn * std::sqrt(kt_ / kn_);
    for (std::size_t q = first; q < last; ++q) {
      Contact& k = c[q];
      Scalar* xi = state + std::size_t(k.slot) * 3;
      Vec3 spring(xi[0], xi[1], xi[2]);
      const Vec3 v = b.v[i] + b.w[i].cross(k.ri) - b.v[j] - b.w[j].cross(k.rj);
      const Scalar vn = v.dot(k.n);
      const Vec3 vt = v - vn * k.n;
      Scalar fn = kn_ * k.overlap - cn * vn;
      if (fn < 0) fn = 0;
      // Keep the spring in the current tangent plane, with its length.
      const Scalar len = spring.norm();
      spring -= spring.dot(k.n) * k.n;
      if (const Scalar l2 = spring.norm(); l2 > 0) spring *= len / l2;
      spring += vt * dt;
      Vec3 ft = -kt_ * spring - ct * vt;
      const Scalar fmax = mu_ * fn;
      if (ft.norm() > fmax) {
        // Sliding: the force is capped and the spring holds what it can.
        ft = ft.norm() > 0 ? Vec3(ft * (fmax / ft.norm())) : Vec3::Zero();
        spring = kt_ > 0 ? Vec3(-ft / kt_) : Vec3::Zero();
        totals.dissipated += fmax * vt.norm() * dt;
      } else {
        totals.dissipated += ct * vt.squaredNorm() * dt;
      }
      totals.dissipated += cn * vn * vn * dt * (fn > 0 ? 1 : 0);
      k.force = fn * k.n + ft;
      k.couple.setZero();
      xi[0] = spring.x();
      xi[1] = spring.y();
      xi[2] = spring.z();
      totals.elasticEnergy += 0.5 * kn_ * k.overlap * k.overlap + 0.5 * kt_ * spring.squaredNorm();
      if (fn > 0) ++totals.active;
    }
    first = last;
  }
}

} // namespace vedo::poly
