#include "Brownian.hpp"
#include "MediumParams.hpp"
#include "Physics.hpp"
#include "vedo/BuiltinMotion.hpp"

#include <cmath>

namespace vedo::colloids {

namespace {
constexpr std::uint64_t kStream = 0x42524F574E49414Eull; // "BROWNIAN"
} // namespace

ParamSpecs Brownian::specs() {
  return mediumSpecs();
}

Brownian::Brownian(const Params& p)
    : mu_(p.scalar("viscosity")), kT_(kBoltzmann * p.scalar("temperature")),
      rhoFluid_(p.scalar("fluid_density")), plane_(p.text("plane")) {}

Scalar Brownian::kickDrift(const MotionContext& c, BodyStore& b, const Index* ids,
                           std::size_t n) const {
  const Scalar dt = c.dt;
  const Vec3 g = c.fieldAcceleration;
  Scalar work = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = ids[k];
    if (b.invMass[i] == 0) continue;
    const Scalar m = b.mass[i], a = b.radius[i];
    const Scalar mf = rhoFluid_ * 4.0 / 3.0 * kPi * a * a * a;
    std::uint64_t st = hashKeys(c.seed ^ kStream, b.id[i], c.step);
    Vec3 nt, nr;
    plane_.thermal(st, nt, nr);

    const Scalar zeta = 6 * kPi * mu_ * a;
    const Vec3 drift = plane_.inPlane(b.f[i] + (m - mf) * g) / zeta;
    const Vec3 dx = drift * dt + plane_.inPlane(std::sqrt(2 * kT_ * dt / zeta) * nt);
    // The medium takes all the work the forces do (overdamped): bath work =
    // change of kinetic energy minus the work of contact and field forces.
    work += 0.5 * m * (drift.squaredNorm() - b.v[i].squaredNorm()) - (b.f[i] + m * g).dot(dx);
    b.x[i] += dx;
    b.v[i] = drift;

    const Scalar I = b.inertia[i].x();
    if (b.invInertia[i].x() == 0 || I <= 0) continue;
    const Scalar zr = 8 * kPi * mu_ * a * a * a;
    const Vec3 spin = plane_.aboutNormal(b.t[i]) / zr;
    const Vec3 turn = spin * dt + plane_.aboutNormal(std::sqrt(2 * kT_ * dt / zr) * nr);
    work += 0.5 * I * (spin.squaredNorm() - b.w[i].squaredNorm()) - b.t[i].dot(turn);
    b.q[i] = integrateRotation(b.q[i], turn / dt, dt);
    b.w[i] = spin;
  }
  return work;
}

} // namespace vedo::colloids
