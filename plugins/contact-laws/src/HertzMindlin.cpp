#include "HertzMindlin.hpp"
#include "LawMath.hpp"
#include "vedo/Error.hpp"
#include "vedo/HotLoop.hpp"
#include "vedo/law/Cohesion.hpp"
#include "vedo/law/Mixing.hpp"
#include "vedo/law/RollingResistance.hpp"
#include "vedo/law/TimeStep.hpp"

#include <algorithm>

namespace vedo::laws {

ParamSpecs HertzMindlin::specs() {
  return {
      exclusiveMin(scalarParam("youngs_modulus", "Pa", 0, 0, kInf,
                               "Young's modulus E of both bodies (or give the effective moduli, "
                               "or take them from materials)")),
      exclusiveMin(scalarParam("poisson_ratio", "-", 0, -1, 0.5,
                               "Poisson's ratio nu of both bodies, with youngs_modulus")),
      exclusiveMin(scalarParam("effective_youngs_modulus", "Pa", 0, 0, kInf,
                               "E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2), instead of youngs_modulus "
                               "and poisson_ratio (set from materials)")),
      exclusiveMin(scalarParam("effective_shear_modulus", "Pa", 0, 0, kInf,
                               "G* = 1/((2-nu1)/G1 + (2-nu2)/G2), with effective_youngs_modulus")),
      exclusiveMin(requiredScalar("restitution", "-", 0, 1, "coefficient of restitution e")),
      requiredScalar("friction", "-", 0, kInf, "Coulomb friction coefficient mu"),
      law::tangentialRuleSpec(),
      law::RollingResistance::specs()[0],
      law::RollingResistance::specs()[1],
      law::RollingResistance::specs()[2],
      law::Cohesion::specs()[0],
      law::Cohesion::specs()[1],
      law::Cohesion::specs()[2],
      law::Cohesion::specs()[3],
      law::Cohesion::specs()[4],
      textParam("no_tension", "false", {"true", "false"},
                "clamp the normal force at zero (the damped end of a contact would pull)"),
  };
}

HertzMindlin::HertzMindlin(const Params& p) {
  const bool byMaterial = p.given("youngs_modulus") || p.given("poisson_ratio");
  const bool byEffective =
      p.given("effective_youngs_modulus") || p.given("effective_shear_modulus");
  if (byMaterial && byEffective)
    throw InputError(p.given("effective_youngs_modulus") ? p.loc("effective_youngs_modulus")
                                                         : p.loc("effective_shear_modulus"),
                     "hertz-mindlin: give youngs_modulus and poisson_ratio (one material) or "
                     "effective_youngs_modulus and effective_shear_modulus, not both");
  if (byEffective) {
    if (!p.given("effective_youngs_modulus") || !p.given("effective_shear_modulus"))
      throw InputError(p.where(), "hertz-mindlin needs both effective_youngs_modulus and "
                                  "effective_shear_modulus (Pa, > 0)");
    yStar_ = p.scalar("effective_youngs_modulus");
    gStar_ = p.scalar("effective_shear_modulus");
  } else {
    if (!p.given("youngs_modulus") || !p.given("poisson_ratio"))
      throw InputError(p.where(),
                       "hertz-mindlin needs parameter 'youngs_modulus' (Pa, > 0) and "
                       "'poisson_ratio' (-, in (-1, 0.5]), or effective_youngs_modulus and "
                       "effective_shear_modulus, or materials of both groups");
    const Scalar E = p.scalar("youngs_modulus"), nu = p.scalar("poisson_ratio");
    E_ = E, nu_ = nu;
    yStar_ = law::effectiveYoung(E, nu, E, nu); // E / (2 (1 - nu^2))
    gStar_ = law::effectiveShear(E, nu, E, nu); // E / (4 (2 - nu)(1 + nu))
  }
  const Scalar e = p.scalar("restitution");
  mu_ = p.scalar("friction");
  rule_ = law::tangentialRule(p);
  rolling_ = law::RollingResistance(p);
  cohesion_ = law::Cohesion(p);
  noTension_ = p.text("no_tension") == "true";
  const Scalar le = std::log(e);
  beta_ = le / std::sqrt(le * le + kPi * kPi);
  kn0_ = 4.0 / 3.0 * yStar_;
  kt0_ = 8 * gStar_;
  // S_n = 2 Y* s, S_t = 8 G* s, so gamma = -2 sqrt(5/6) beta sqrt(S m*).
  const Scalar g0 = -2 * std::sqrt(5.0 / 6.0) * beta_;
  gn0_ = g0 * std::sqrt(2 * yStar_);
  gt0_ = g0 * std::sqrt(8 * gStar_);
}

std::vector<TimeStepEstimate> HertzMindlin::criticalTimeSteps(const TimeStepBasis& b) const {
  std::vector<TimeStepEstimate> out;
  if (!(b.mass > 0 && b.radius > 0)) return out;
  if (E_ > 0) {
    const Scalar rho = b.mass / (4.0 / 3.0 * kPi * b.radius * b.radius * b.radius);
    out.push_back(law::rayleighEstimate(b.radius, rho, law::shearModulus(E_, nu_), nu_));
  }
  if (b.speed > 0)
    out.push_back(
        law::contactEstimate(law::atSpeed("Hertz contact time", b.speed),
                             law::hertzContactTime(0.5 * b.mass, 0.5 * b.radius, yStar_, b.speed)));
  return out;
}

Scalar HertzMindlin::peakOverlap(const TimeStepBasis& b) const {
  if (!(b.mass > 0 && b.radius > 0 && b.speed > 0)) return 0;
  return law::hertzPeakOverlap(0.5 * b.mass, 0.5 * b.radius, yStar_, b.speed);
}

namespace {
// Out of line so that the message building stays out of the hot loop.
[[noreturn]] __attribute__((noinline, cold)) void flatContact(const BodyStore& b,
                                                              const Contact& c) {
  throw SimulationFault("hertz-mindlin: contact with infinite curvature radius (flat on flat) "
                        "between bodies " +
                        std::to_string(b.id[c.i]) + " and " + std::to_string(b.id[c.j]));
}

// A block of contacts in structure-of-arrays form, so that the law's
// arithmetic runs as one vector loop (SIMD across contacts).
constexpr std::size_t kBlock = 64;
struct Lanes {
  alignas(64) Scalar nx[kBlock], ny[kBlock], nz[kBlock]; // normal
  alignas(64) Scalar vx[kBlock], vy[kBlock], vz[kBlock]; // contact point velocity, i rel. j
  alignas(64) Scalar hx[kBlock], hy[kBlock], hz[kBlock]; // tangential history in, out
  alignas(64) Scalar fx[kBlock], fy[kBlock], fz[kBlock]; // force on i
  alignas(64) Scalar delta[kBlock], radius[kBlock], imSum[kBlock];
  alignas(64) Scalar energy[kBlock], dissipated[kBlock];
  alignas(64) Scalar fn[kBlock], kn[kBlock], vn[kBlock]; // for rolling and cohesion
};

// Gather, compute, scatter. The middle loop is branch-free (both the stick
// and the slip result are formed and one is selected, in
// law::coulombSpring), so it vectorises; the clones of VEDO_HOT_LOOP give it
// the CPU's vector width. The tangential rule is a template parameter.
template <law::TangentialRule Rule>
VEDO_HOT_LOOP void hertzBatch(const HertzMindlin::Coefficients& K, const BodyStore& b, Scalar dt,
                              Contact* contacts, std::size_t n, Scalar* state, Lanes& L,
                              SolveTotals& totals) {
  const Vec3* v = b.v.data();
  const Vec3* w = b.w.data();
  const Scalar* invMass = b.invMass.data();
  const Scalar mu = K.mu, kn0 = K.kn0, kt0 = K.kt0, gn0 = K.gn0, gt0 = K.gt0;
  const bool noTension = K.noTension;
  const unsigned stride = K.stride;
  const law::RollingResistance& rolling = *K.rolling;
  const law::Cohesion& cohesion = *K.cohesion;
  Scalar energy = 0, dissipated = 0;
  std::uint64_t active = 0;
  for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
    const std::size_t m = std::min(kBlock, n - b0);
    Contact* blk = contacts + b0;
    for (std::size_t k = 0; k < m; ++k) {
      const Contact& c = blk[k];
      if (c.overlap > 0 && !(c.radius < kInf)) flatContact(b, c);
      // With ri = -c_i n and rj = c_j n, the tangential part of the contact
      // point velocity is the reference's v_t + n x (c_i w_i + c_j w_j).
      const Vec3 vc = contactVelocity(v, w, c);
      const Scalar* h = state + std::size_t(c.slot) * stride;
      L.nx[k] = c.n.x(), L.ny[k] = c.n.y(), L.nz[k] = c.n.z();
      L.vx[k] = vc.x(), L.vy[k] = vc.y(), L.vz[k] = vc.z();
      L.hx[k] = h[0], L.hy[k] = h[1], L.hz[k] = h[2];
      L.delta[k] = c.overlap;
      L.radius[k] = c.radius;
      L.imSum[k] = invMass[c.i] + invMass[c.j];
    }
#pragma omp simd
    for (std::size_t k = 0; k < m; ++k) {
      const Scalar nx = L.nx[k], ny = L.ny[k], nz = L.nz[k];
      const Scalar delta = L.delta[k], R = L.radius[k];
      const bool on = delta > 0;
      // One division: r = 1/(s (1/m_i + 1/m_j)) gives sqrt(s m*) = s sqrt(r)
      // and 1/s = r (1/m_i + 1/m_j). Lanes out of contact compute garbage
      // (inf, NaN) that the selection at the end discards.
      const Scalar s = std::sqrt(on ? R * delta : Scalar(1));
      const Scalar r = 1 / (s * L.imSum[k]);
      const Scalar sm = s * std::sqrt(r);
      const Scalar invS = r * L.imSum[k];
      const Scalar kn = kn0 * s, kt = kt0 * s;
      const Scalar gn = gn0 * sm, gt = gt0 * sm;

      const Scalar vn = L.vx[k] * nx + L.vy[k] * ny + L.vz[k] * nz;
      const Scalar tx = L.vx[k] - vn * nx, ty = L.vy[k] - vn * ny, tz = L.vz[k] - vn * nz;
      const Scalar fel = kn * delta;
      const Scalar fv = fel - gn * vn;
      const bool clamp = noTension && fv < 0;
      const Scalar fn = clamp ? Scalar(0) : fv;

      Scalar xx = L.hx[k] + tx * dt, xy = L.hy[k] + ty * dt, xz = L.hz[k] + tz * dt;
      const Scalar xn = xx * nx + xy * ny + xz * nz;
      xx -= xn * nx, xy -= xn * ny, xz -= xn * nz;
      const law::TangentialOut t = law::coulombSpring<Rule>(xx, xy, xz, tx, ty, tz, kt, gt,
                                                            mu * law::capNormal<Rule>(fn), dt);
      const Scalar ftx = t.fx, fty = t.fy, ftz = t.fz;
      // The normal dashpot's work; clamped, the force's deficit f_el v_n dt.
      Scalar d = t.dissipated + (clamp ? fel * vn * dt : gn * vn * vn * dt);
      // Hertz: integral of 4/3 Y* sqrt(R*) d^1.5 = 2/5 k_n delta^2.
      const Scalar xi2 = xx * xx + xy * xy + xz * xz;
      const Scalar e = 0.4 * kn * delta * delta + 0.5 * kt * xi2;
      // 1/2 k_t(delta) |xi|^2 is not a potential: when k_t changes with the
      // overlap, the spring energy changes by 1/2 |xi|^2 dk_t without work.
      // Booking -1/2 |xi|^2 dk_t (dk_t = -k_t v_n dt / (2 delta), and
      // k_t / delta = kt0 R* / s) keeps kinetic + elastic + dissipated
      // constant; it is of either sign.
      d += 0.25 * kt0 * R * invS * xi2 * vn * dt;
      // Out of contact: no force, and the reference drops the history.
      L.fx[k] = on ? fn * nx + ftx : Scalar(0);
      L.fy[k] = on ? fn * ny + fty : Scalar(0);
      L.fz[k] = on ? fn * nz + ftz : Scalar(0);
      L.hx[k] = on ? xx : Scalar(0);
      L.hy[k] = on ? xy : Scalar(0);
      L.hz[k] = on ? xz : Scalar(0);
      L.energy[k] = on ? e : Scalar(0);
      L.dissipated[k] = on ? d : Scalar(0);
      L.fn[k] = fn;
      L.kn[k] = kn;
      L.vn[k] = vn;
    }
    for (std::size_t k = 0; k < m; ++k) {
      Contact& c = blk[k];
      Scalar* h = state + std::size_t(c.slot) * stride;
      c.force = Vec3(L.fx[k], L.fy[k], L.fz[k]);
      h[0] = L.hx[k], h[1] = L.hy[k], h[2] = L.hz[k];
      // Rolling resistance (if any) contact by contact, outside the vector
      // loop: without it this costs one predictable branch.
      if (!rolling.on() || !(c.overlap > 0)) {
        c.couple.setZero();
        for (unsigned q = 3; q < stride; ++q) h[q] = 0;
      } else {
        rolling.apply(c, w, invMass, L.fn[k], L.kn[k], dt, h + 3, L.energy[k], L.dissipated[k]);
      }
      // Cohesion after the friction cap (set by the contact force alone).
      if (cohesion.on()) {
        if (const Scalar fc = cohesion.force(c.overlap, c.radius); fc > 0) {
          const Scalar vn = c.overlap > 0 ? L.vn[k] : contactVelocity(v, w, c).dot(c.n);
          c.force -= fc * c.n;
          L.dissipated[k] += fc * vn * dt;
          active += !(c.overlap > 0);
        }
      }
      // In order, so that the sums do not depend on the vector width.
      energy += L.energy[k];
      dissipated += L.dissipated[k];
      active += c.overlap > 0; // delta > 0 always carries the elastic force
    }
  }
  totals.elasticEnergy += energy;
  totals.dissipated += dissipated;
  totals.active += active;
}
} // namespace

void HertzMindlin::solve(const InteractionContext& ctx, Contact* contacts, std::size_t n,
                         Scalar* state, SolveTotals& totals) const {
  Lanes lanes;
  const Coefficients K{mu_, kn0_, kt0_, gn0_, gt0_, noTension_, stateSize(), &rolling_, &cohesion_};
  if (rule_ == law::TangentialRule::Exact)
    hertzBatch<law::TangentialRule::Exact>(K, *ctx.bodies, ctx.dt, contacts, n, state, lanes,
                                           totals);
  else
    hertzBatch<law::TangentialRule::Liggghts>(K, *ctx.bodies, ctx.dt, contacts, n, state, lanes,
                                              totals);
}

} // namespace vedo::laws
