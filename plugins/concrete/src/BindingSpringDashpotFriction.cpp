#include "BindingSpringDashpotFriction.hpp"
#include "SpringDashpot.hpp"
#include "vedo/LinearDamping.hpp"

namespace vedo::concrete {

ParamSpecs BindingSpringDashpotFriction::specs() {
  return {
      exclusiveMin(requiredScalar("kn", "N/m", 0, kInf, "normal spring stiffness")),
      exclusiveMin(scalarParam("restitution", "-", 1.0, 0, 1,
                               "normal restitution e of an unbound impact; sets the normal damping "
                               "(give this or damping_ratio)")),
      scalarParam("damping_ratio", "-", 0.0, 0, kInf,
                  "normal damping ratio zeta (give this or restitution)"),
      scalarParam("kt", "N/m", 0.0, 0, kInf, "tangential spring stiffness; 0 = 2/7 kn"),
      scalarParam("tangential_damping_ratio", "-", 0.0, 0, kInf,
                  "tangential damping ratio; if not given, equal to the normal one"),
      scalarParam("friction", "-", 0.0, 0, kInf, "Coulomb friction coefficient mu"),
      scalarParam("binding_force", "N", 0.0, 0, kInf,
                  "constant attraction F_b between objects that have touched; a pull above it "
                  "separates them"),
      scalarParam("capture_distance", "m", 0.0, 0, kInf,
                  "gap up to which a bound pair stays bound (and pulled by F_b)"),
  };
}

BindingSpringDashpotFriction::BindingSpringDashpotFriction(const Params& p)
    : kn_(p.scalar("kn")), kt_(p.scalar("kt")), zetaN_(0), zetaT_(0), mu_(p.scalar("friction")),
      fb_(p.scalar("binding_force")), capture_(p.scalar("capture_distance")), cn_(0), ct_(0) {
  const DampingRatios z = dampingRatios(p);
  zetaN_ = z.normal;
  zetaT_ = z.tangential;
  if (kt_ == 0) kt_ = 2.0 / 7.0 * kn_;
  cn_ = 2 * zetaN_ * std::sqrt(kn_);
  ct_ = 2 * zetaT_ * std::sqrt(kt_);
}

void BindingSpringDashpotFriction::solve(const InteractionContext& ctx, Contact* contacts,
                                         std::size_t n, Scalar* state, SolveTotals& totals) const {
  const BodyStore& b = *ctx.bodies;
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar dt = ctx.dt;
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;

  for (std::size_t k = 0; k < n; ++k) {
    Contact& c = contacts[k];
    Scalar* st = state + std::size_t(c.slot) * StateSize;
    Eigen::Map<Vec3> xi(st + XiX);
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (delta > 0) st[Bound] = 1;
    if (st[Bound] == 0 || !(-delta < capture_ || delta > 0)) {
      // Never touched, or opened beyond the capture distance: free.
      st[Bound] = 0;
      c.force.setZero();
      xi.setZero();
      continue;
    }
    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(c.n);
    ++active;
    if (!(delta > 0)) {
      // Bound across a small gap: only the binding force acts.
      c.force = -fb_ * c.n;
      xi.setZero();
      dissipated += fb_ * vn * dt;
      continue;
    }
    const Scalar sqm = std::sqrt(1 / (invMass[c.i] + invMass[c.j]));
    const Scalar gn = cn_ * sqm, gt = ct_ * sqm;
    const Vec3 vt = vc - vn * c.n;
    const Scalar fel = kn_ * delta;
    const Scalar fsd = fel - gn * vn; // ISwSDF's normal force
    const Scalar fn = fsd - fb_;
    dissipated -= (fn - fel) * vn * dt;
    const Vec3 ft = tangentialForce(xi, c.n, vt, kt_, gt, mu_ * std::abs(fsd), dt, dissipated);
    c.force = fn * c.n + ft;
    energy += 0.5 * kn_ * delta * delta + 0.5 * kt_ * xi.squaredNorm();
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::concrete
