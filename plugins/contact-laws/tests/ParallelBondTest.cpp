// The parallel bond as a beam of length L = R_i + R_j with E = k_n L and
// G = k_s L (Potyondy & Cundall 2004): axial force E A d / L, shear force
// G A d / L, bending moment E I (relative rotation) / L and twisting moment
// G J (relative twist) / L, for one increment of prescribed motion; and it
// breaks at its strength (a load 1e-9 below holds, 1e-9 above breaks).
#include "ParallelBond.hpp"
#include "LawTestKit.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::ParallelBond;

namespace {

constexpr double kKn = 1e12, kKs = 4e11, kLambda = 0.8;

ParallelBond bond(double sigmaC = INFINITY, double tauC = INFINITY) {
  vedo::RawParams p{{"normal_stiffness", num(kKn)},
                    {"shear_stiffness", num(kKs)},
                    {"radius_multiplier", num(kLambda)}};
  if (std::isfinite(sigmaC)) p["tensile_strength"] = num(sigmaC);
  if (std::isfinite(tauC)) p["shear_strength"] = num(tauC);
  return make<ParallelBond>(p);
}

struct Beam {
  double rb = kLambda * kR, L = 2 * kR;
  double A = kPi * rb * rb, I = kPi * rb * rb * rb * rb / 4, J = kPi * rb * rb * rb * rb / 2;
  double E = kKn * L, G = kKs * L;
};

// Sphere i at +x, j at -x, touching (n = +x); one solve of dt = 1 s with the
// given velocities and spins, i.e. displacements and rotations.
struct Result {
  vedo::Contact c;
  std::vector<double> state;
  vedo::SolveTotals tot;
};
Result load(const ParallelBond& law, const Vec3& vi, const Vec3& wi, const Vec3& wj,
            std::vector<double> state = {}) {
  MiniWorld w(law, 1.0);
  w.addSphere(Vec3(kR, 0, 0), vi);
  w.addSphere(Vec3(-kR, 0, 0), Vec3::Zero());
  w.b.w[0] = wi;
  w.b.w[1] = wj;
  w.pairs.emplace_back(0, 1);
  w.state = state.empty() ? std::vector<double>(law.stateSize(), 0) : state;
  Result r{w.geometry(0), {}, {}};
  law.solve(w.ctx(), &r.c, 1, w.state.data(), r.tot);
  r.state = w.state;
  return r;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

} // namespace

TEST_CASE("parallel bond: tension, shear, bending and twist against beam theory") {
  const ParallelBond law = bond();
  const Beam B;
  const double d = 1e-7, th = 1e-5;
  SECTION("tension: F = E A d / L, pulling i back") {
    const Result r = load(law, Vec3(d, 0, 0), Vec3::Zero(), Vec3::Zero());
    CHECK(rel(-r.c.force.x(), B.E * B.A * d / B.L) < 1e-12);
    CHECK(r.c.couple.isZero(0));
    CHECK(rel(r.tot.elasticEnergy, 0.5 * B.E * B.A / B.L * d * d) < 1e-12);
  }
  SECTION("shear: F = G A d / L") {
    // Translate i along y; the contact point moves with it.
    const Result r = load(law, Vec3(0, d, 0), Vec3::Zero(), Vec3::Zero());
    CHECK(rel(-r.c.force.y(), B.G * B.A * d / B.L) < 1e-12);
    CHECK(std::abs(r.c.force.x()) + std::abs(r.c.force.z()) == 0);
  }
  SECTION("bending: M = E I (2 theta) / L for end rotations +-theta") {
    // Opposite spins about z leave the contact point at rest: pure bending.
    const Result r = load(law, Vec3::Zero(), Vec3(0, 0, th), Vec3(0, 0, -th));
    CHECK(r.c.force.norm() < 1e-12 * B.E * B.A * d / B.L);
    CHECK(rel(-r.c.couple.z(), B.E * B.I * 2 * th / B.L) < 1e-12);
  }
  SECTION("twist: M = G J (relative twist) / L") {
    const Result r = load(law, Vec3::Zero(), Vec3(th, 0, 0), Vec3::Zero());
    CHECK(rel(-r.c.couple.x(), B.G * B.J * th / B.L) < 1e-12);
    CHECK(r.c.force.isZero(0));
  }
}

TEST_CASE("parallel bond: breaks at its tensile and shear strengths") {
  const Beam B;
  const double d = 1e-7, th = 1e-5;
  // Tension plus bending: sigma = F / A + M R_b / I.
  const double F = kKn * B.A * d, M = kKn * B.I * 2 * th;
  const double sigma = F / B.A + M * B.rb / B.I;
  {
    const ParallelBond holds = bond(sigma * (1 + 1e-9));
    const Result r = load(holds, Vec3(d, 0, 0), Vec3(0, 0, th), Vec3(0, 0, -th));
    CHECK_FALSE(holds.broken(r.state.data()));
    CHECK(r.tot.active == 1);
  }
  {
    const ParallelBond breaks = bond(sigma * (1 - 1e-9));
    const Result r = load(breaks, Vec3(d, 0, 0), Vec3(0, 0, th), Vec3(0, 0, -th));
    CHECK(breaks.broken(r.state.data()));
    CHECK(r.c.force.isZero(0));
    CHECK(r.tot.elasticEnergy == 0);
    CHECK(r.tot.dissipated > 0); // the stored energy, lost with the bond
  }
  // Shear plus twist: tau = |F_s| / A + |M_t| R_b / J.
  const double Fs = kKs * B.A * d, Mt = kKs * B.J * th;
  const double tau = Fs / B.A + Mt * B.rb / B.J;
  CHECK_FALSE(bond(INFINITY, tau * (1 + 1e-9))
                  .broken(load(bond(INFINITY, tau * (1 + 1e-9)), Vec3(0, d, 0), Vec3(th, 0, 0),
                               Vec3::Zero())
                              .state.data()));
  const ParallelBond sb = bond(INFINITY, tau * (1 - 1e-9));
  CHECK(sb.broken(load(sb, Vec3(0, d, 0), Vec3(th, 0, 0), Vec3::Zero()).state.data()));
}
