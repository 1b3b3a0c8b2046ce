#include "HertzMindlin.hpp"
#include "LawMath.hpp"
#include "vedo/Error.hpp"

namespace vedo::laws {

ParamSpecs HertzMindlin::specs() {
  return {
      exclusiveMin(
          requiredScalar("youngs_modulus", "Pa", 0, kInf, "Young's modulus E of both bodies")),
      exclusiveMin(requiredScalar("poisson_ratio", "-", -1, 0.5, "Poisson's ratio nu")),
      exclusiveMin(requiredScalar("restitution", "-", 0, 1, "coefficient of restitution e")),
      requiredScalar("friction", "-", 0, kInf, "Coulomb friction coefficient mu"),
  };
}

HertzMindlin::HertzMindlin(const Params& p) {
  const Scalar E = p.scalar("youngs_modulus"), nu = p.scalar("poisson_ratio");
  const Scalar e = p.scalar("restitution");
  mu_ = p.scalar("friction");
  yStar_ = E / (2 * (1 - nu * nu));
  gStar_ = E / (4 * (2 - nu) * (1 + nu));
  const Scalar le = std::log(e);
  beta_ = le / std::sqrt(le * le + kPi * kPi);
  kn0_ = 4.0 / 3.0 * yStar_;
  kt0_ = 8 * gStar_;
  // S_n = 2 Y* s, S_t = 8 G* s, so gamma = -2 sqrt(5/6) beta sqrt(S m*).
  const Scalar g0 = -2 * std::sqrt(5.0 / 6.0) * beta_;
  gn0_ = g0 * std::sqrt(2 * yStar_);
  gt0_ = g0 * std::sqrt(8 * gStar_);
}

namespace {
// Out of line so that the message building stays out of the hot loop.
[[noreturn]] __attribute__((noinline, cold)) void flatContact(const BodyStore& b,
                                                              const Contact& c) {
  throw SimulationFault("hertz-mindlin: contact with infinite curvature radius (flat on flat) "
                        "between bodies " +
                        std::to_string(b.id[c.i]) + " and " + std::to_string(b.id[c.j]));
}
} // namespace

void HertzMindlin::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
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
    Scalar* hist = state + std::size_t(c.slot) * 3;
    c.couple.setZero();
    const Scalar delta = c.overlap;
    if (!(delta > 0)) {
      // The reference drops the history once the overlap is gone.
      c.force.setZero();
      hist[0] = hist[1] = hist[2] = 0;
      continue;
    }
    if (!(c.radius < kInf)) flatContact(b, c);
    const Vec3 nrm = c.n;
    // One division: r = 1/(s (1/m_i + 1/m_j)) gives sqrt(s m*) = s sqrt(r)
    // and 1/s = r (1/m_i + 1/m_j).
    const Scalar s = std::sqrt(c.radius * delta);
    const Scalar imSum = invMass[c.i] + invMass[c.j];
    const Scalar r = 1 / (s * imSum);
    const Scalar sm = s * std::sqrt(r);
    const Scalar invS = r * imSum;
    const Scalar kn = kn0_ * s, kt = kt0_ * s;
    const Scalar gn = gn0_ * sm, gt = gt0_ * sm;

    // With ri = -c_i n and rj = c_j n, the tangential part of the contact
    // point velocity is the reference's v_t + n x (c_i w_i + c_j w_j).
    const Vec3 vc = contactVelocity(v, w, c);
    const Scalar vn = vc.dot(nrm);
    const Vec3 vtr = vc - vn * nrm;
    const Scalar fn = kn * delta - gn * vn;

    Vec3 xi = Vec3(hist[0], hist[1], hist[2]) + vtr * dt;
    xi -= xi.dot(nrm) * nrm;
    Vec3 ft = -kt * xi;
    const Scalar cap = mu_ * std::abs(fn);
    const Scalar ft2 = ft.squaredNorm();
    if (ft2 > cap * cap) {
      // Sliding: scale spring and history onto the cone, no damping.
      const Scalar ratio = cap / std::sqrt(ft2);
      ft *= ratio;
      dissipated += cap * (1 - ratio) * xi.norm(); // slip work
      xi *= ratio;
    } else {
      ft -= gt * vtr;
      dissipated += gt * vtr.squaredNorm() * dt;
    }
    dissipated += gn * vn * vn * dt;

    hist[0] = xi.x();
    hist[1] = xi.y();
    hist[2] = xi.z();
    c.force = fn * nrm + ft;
    // Hertz: integral of 4/3 Y* sqrt(R*) d^1.5 = 2/5 k_n delta^2.
    const Scalar xi2 = xi.squaredNorm();
    energy += 0.4 * kn * delta * delta + 0.5 * kt * xi2;
    // 1/2 k_t(delta) |xi|^2 is not a potential: when k_t changes with the
    // overlap, the spring energy changes by 1/2 |xi|^2 dk_t without work.
    // Booking -1/2 |xi|^2 dk_t (dk_t = -k_t v_n dt / (2 delta), and
    // k_t / delta = kt0 R* / s) keeps kinetic + elastic + dissipated
    // constant; it is of either sign.
    dissipated += 0.25 * kt0_ * c.radius * invS * xi2 * vn * dt;
    ++active; // delta > 0 always carries the elastic force
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}

} // namespace vedo::laws
