#include "Langevin.hpp"
#include "MediumParams.hpp"
#include "Physics.hpp"
#include "vedo/BuiltinMotion.hpp"

#include <cmath>

namespace vedo::colloids {

namespace {
// Separates this law's random streams from any other law using the run seed.
constexpr std::uint64_t kStream = 0x4C414E4745564E31ull; // "LANGEVN1"
} // namespace

ParamSpecs Langevin::specs() {
  return mediumSpecs();
}

Langevin::Langevin(const Params& p)
    : mu_(p.scalar("viscosity")), kT_(kBoltzmann * p.scalar("temperature")),
      rhoFluid_(p.scalar("fluid_density")), plane_(p.text("plane")) {}

Scalar Langevin::kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                           std::size_t n) const {
  const Scalar dt = c.dt, h = 0.5 * dt;
  const Vec3 g = c.fieldAcceleration;
  Scalar work = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = ids[k];
    if (b.invMass[i] == 0) continue;
    const Scalar m = b.mass[i], a = b.radius[i];
    const Scalar mf = rhoFluid_ * 4.0 / 3.0 * kPi * a * a * a; // displaced fluid
    const Vec3 fk = plane_.inPlane(b.f[i] + (m - mf) * g);     // force of the kicks

    // Independent of thread count and body order: keyed by (seed, id, step).
    std::uint64_t st = hashKeys(c.seed ^ kStream, b.id[i], c.step);
    Vec3 nt, nr;
    plane_.thermal(st, nt, nr);

    // Translation. GJF: b = 1/(1 + zeta dt/2m), a = (1 - zeta dt/2m) b; the
    // random impulse beta has variance 2 zeta kT dt per component.
    const Scalar zeta = 6 * kPi * mu_ * a;
    const Scalar gb = 1 / (1 + zeta * dt / (2 * m)), ga = (1 - zeta * dt / (2 * m)) * gb;
    const Scalar sb = std::sqrt(gb);
    const Vec3 beta = plane_.inPlane(std::sqrt(2 * zeta * kT_ * dt) * nt);
    const Vec3 v1 = plane_.inPlane(b.v[i]) + fk * (h / m); // plain half kick
    const Vec3 u = sb * (v1 + beta / (2 * m));             // GJF half-step velocity
    const Vec3 dx = sb * dt * u;
    const Vec3 v2 = (ga / sb) * u + beta / (2 * m);
    b.x[i] += dx;
    b.v[i] = v2;
    // Bath work, defined so that kinetic + potential - work is exactly
    // conserved under constant forces: the kinetic energy the thermal update
    // changed (the second kick then adds h fk.(v2 - v1) more than it would
    // have to v1), minus the work the kick force does over the displacement
    // the bath added to the plain drift, minus the buoyancy's work, which the
    // kernel's field potential does not know about.
    work += 0.5 * m * (v2.squaredNorm() - v1.squaredNorm()) + h * fk.dot(v2 - v1) -
            fk.dot(dx - dt * v1) - mf * g.dot(plane_.inPlane(dx));

    // Rotation, same scheme with zeta_r = 8 pi mu a^3. Central forces exert
    // no torque, so this is thermal tumbling plus whatever torque others add.
    const Scalar I = b.inertia[i].x();
    if (b.invInertia[i].x() == 0 || I <= 0) continue;
    const Scalar zr = 8 * kPi * mu_ * a * a * a;
    const Scalar rb = 1 / (1 + zr * dt / (2 * I)), ra = (1 - zr * dt / (2 * I)) * rb;
    const Scalar srb = std::sqrt(rb);
    const Vec3 betaR = plane_.aboutNormal(std::sqrt(2 * zr * kT_ * dt) * nr);
    const Vec3 w1 = plane_.aboutNormal(b.w[i]) + plane_.aboutNormal(b.t[i]) * (h / I);
    const Vec3 uw = srb * (w1 + betaR / (2 * I));
    b.q[i] = integrateRotation(b.q[i], srb * uw, dt);
    const Vec3 w2 = (ra / srb) * uw + betaR / (2 * I);
    b.w[i] = w2;
    work += 0.5 * I * (w2.squaredNorm() - w1.squaredNorm()) +
            h * plane_.aboutNormal(b.t[i]).dot(w2 - w1);
  }
  return work;
}

Scalar Langevin::kick(const MotionContext& c, BodyStore& b, const Index* ids, std::size_t n) const {
  const Scalar h = 0.5 * c.dt;
  const Vec3 g = c.fieldAcceleration;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = ids[k];
    if (b.invMass[i] == 0) continue;
    const Scalar m = b.mass[i], a = b.radius[i];
    const Scalar mf = rhoFluid_ * 4.0 / 3.0 * kPi * a * a * a;
    b.v[i] += plane_.inPlane(b.f[i] + (m - mf) * g) * (h / m);
    if (b.invInertia[i].x() != 0) b.w[i] += plane_.aboutNormal(b.t[i]) * (h / b.inertia[i].x());
  }
  return 0;
}

} // namespace vedo::colloids
