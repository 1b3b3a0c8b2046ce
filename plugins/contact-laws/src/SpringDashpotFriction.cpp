#include "SpringDashpotFriction.hpp"
#include "LawMath.hpp"
#include "vedo/law/EnergyTally.hpp"
#include "vedo/law/History.hpp"
#include "vedo/law/TimeStep.hpp"

namespace vedo::laws {

using law::TangentialRule;

ParamSpecs SpringDashpotFriction::specs() {
  ParamSpecs s = law::LinearSpringDashpot::specs();
  for (const ParamSpec& r : law::RollingResistance::specs()) s.push_back(r);
  for (const ParamSpec& r : law::Cohesion::specs()) s.push_back(r);
  s.push_back(textParam("damping_mass", "reduced", {"reduced", "mean"},
                        "mass in the critical damping: reduced m* (e exact) or the mean of the "
                        "two masses (original VEDO; a wall counts as the body's mass)"));
  s.push_back(textParam("no_tension", "false", {"true", "false"},
                        "clamp the normal force at zero; off by default because clamping "
                        "shortens the contact and raises the restitution above e"));
  return s;
}

SpringDashpotFriction::SpringDashpotFriction(const Params& p)
    : sd_(p), rolling_(p), cohesion_(p), meanMass_(p.text("damping_mass") == "mean"),
      noTension_(p.text("no_tension") == "true") {}

std::vector<TimeStepEstimate>
SpringDashpotFriction::criticalTimeSteps(const TimeStepBasis& b) const {
  if (!(b.mass > 0)) return {};
  return {law::contactEstimate("linear contact time",
                               law::linearContactTime(0.5 * b.mass, sd_.kn, sd_.zetaN))};
}

template <TangentialRule R>
void SpringDashpotFriction::run(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                                Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar* mass = b.mass.data();
  const Scalar dt = ctx.dt;
  law::EnergyTally tally;

  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    law::History h(state, c, stateSize());
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (!(delta > 0)) {
      c.force.setZero();
      h.clear();
      // A liquid bridge across the gap.
      if (const Scalar fc = cohesion_.force(delta, c.radius); fc > 0) {
        c.force = -fc * c.n;
        tally.dissipated += fc * contactVelocity(v, w, c).dot(c.n) * dt;
        ++tally.active;
      }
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
    const Scalar gn = sd_.cn * sqm, gt = sd_.ct * sqm;

    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(c.n);
    const Vec3 vt = vc - vn * c.n;

    const Scalar fel = sd_.kn * delta;
    Scalar fn = fel - gn * vn;
    if (noTension_ && fn < 0) fn = 0;
    tally.dissipated -= (fn - fel) * vn * dt;

    const Vec3 ft = law::tangentialForce<R>(h.vec3(0), c.n, vt, sd_.kt, gt,
                                            sd_.mu * law::capNormal<R>(fn), dt, tally.dissipated);
    // Cohesion pulls after the friction cap is set by the contact force.
    const Scalar fc = cohesion_.force(delta, c.radius);
    tally.dissipated += fc * vn * dt;
    c.force = (fn - fc) * c.n + ft;
    if (rolling_.on())
      rolling_.apply(c, w, invMass, fn, sd_.kn, dt, h.data() + 3, tally.elastic, tally.dissipated);
    tally.elastic += 0.5 * sd_.kn * delta * delta + 0.5 * sd_.kt * h.vec3(0).squaredNorm();
    if (c.force.squaredNorm() != 0) ++tally.active;
  }
  tally.addTo(totals);
}

void SpringDashpotFriction::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                                  Scalar* state, SolveTotals& totals) const {
  if (sd_.rule == TangentialRule::Exact)
    run<TangentialRule::Exact>(ctx, contacts, n, state, totals);
  else
    run<TangentialRule::Liggghts>(ctx, contacts, n, state, totals);
}

} // namespace vedo::laws
