#include "BindingSpringDashpotFriction.hpp"
#include "SpringDashpot.hpp"
#include "vedo/law/EnergyTally.hpp"
#include "vedo/law/History.hpp"

namespace vedo::concrete {

ParamSpecs BindingSpringDashpotFriction::specs() {
  ParamSpecs s = law::LinearSpringDashpot::specs(" of an unbound impact");
  s.push_back(scalarParam("binding_force", "N", 0.0, 0, kInf,
                          "constant attraction F_b between objects that have touched; a pull "
                          "above it separates them"));
  s.push_back(scalarParam("capture_distance", "m", 0.0, 0, kInf,
                          "gap up to which a bound pair stays bound (and pulled by F_b)"));
  return s;
}

BindingSpringDashpotFriction::BindingSpringDashpotFriction(const Params& p)
    : sd_(p), fb_(p.scalar("binding_force")), capture_(p.scalar("capture_distance")) {}

template <law::TangentialRule R>
void BindingSpringDashpotFriction::run(const InteractionContext& ctx, Contact* contacts,
                                       std::size_t n, Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar dt = ctx.dt;
  law::EnergyTally tally;

  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    law::History h(state, c, StateSize);
    Eigen::Map<Vec3> xi = h.vec3(XiX);
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (delta > 0) h[Bound] = 1;
    if (h[Bound] == 0 || !(-delta < capture_ || delta > 0)) {
      // Never touched, or opened beyond the capture distance: free.
      h.clear();
      c.force.setZero();
      continue;
    }
    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(c.n);
    ++tally.active;
    if (!(delta > 0)) {
      // Bound across a small gap: only the binding force acts.
      c.force = -fb_ * c.n;
      xi.setZero();
      tally.dissipated += fb_ * vn * dt;
      continue;
    }
    const Scalar sqm = std::sqrt(1 / (invMass[c.i] + invMass[c.j]));
    const Scalar gn = sd_.cn * sqm, gt = sd_.ct * sqm;
    const Vec3 vt = vc - vn * c.n;
    const Scalar fel = sd_.kn * delta;
    const Scalar fsd = fel - gn * vn; // ISwSDF's normal force
    const Scalar fn = fsd - fb_;
    tally.dissipated -= (fn - fel) * vn * dt;
    // Friction is that of the compressive contact force F_sd (the binding
    // pull presses the bodies together by as much as it pulls them apart).
    const Vec3 ft = law::tangentialForce<R>(xi, c.n, vt, sd_.kt, gt,
                                            sd_.mu * law::capNormal<R>(fsd), dt, tally.dissipated);
    c.force = fn * c.n + ft;
    tally.elastic += 0.5 * sd_.kn * delta * delta + 0.5 * sd_.kt * xi.squaredNorm();
  }
  tally.addTo(totals);
}

void BindingSpringDashpotFriction::solve(const InteractionContext& ctx, Contact* contacts,
                                         std::size_t n, Scalar* state, SolveTotals& totals) const {
  if (sd_.rule == law::TangentialRule::Exact)
    run<law::TangentialRule::Exact>(ctx, contacts, n, state, totals);
  else
    run<law::TangentialRule::Liggghts>(ctx, contacts, n, state, totals);
}

} // namespace vedo::concrete
