// Cohesion parts against their formulas, one pair at rest (no dashpot
// force): the simplified JKR pull-off force of a Hertz contact and the
// capillary bridge's force and rupture distance (Willett et al. 2000).
#include "HertzMindlin.hpp"
#include "LawTestKit.hpp"
#include "SpringDashpotFriction.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::HertzMindlin;
using vedo::laws::SpringDashpotFriction;

namespace {

// Normal force on sphere i (at x) of two equal spheres at rest at overlap delta.
double restingForce(const vedo::ImpactSolver& law, double delta) {
  MiniWorld w(law, 1e-6);
  w.addSphere(Vec3(-(kR - delta / 2), 0, 0), Vec3::Zero());
  w.addSphere(Vec3(kR - delta / 2, 0, 0), Vec3::Zero());
  w.pairs.emplace_back(0, 1);
  w.state.assign(law.stateSize(), 0);
  vedo::Contact c = w.geometry(0);
  vedo::SolveTotals tot;
  law.solve(w.ctx(), &c, 1, w.state.data(), tot);
  return c.force.dot(c.n); // > 0 repulsive
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

} // namespace

TEST_CASE("cohesion: sjkr on Hertz, pull-off force 4 B^3 / (27 A^2)") {
  // F(delta) = A delta^1.5 - B delta with A = 4/3 Y* sqrt(R*), B = 2 pi k_c R*;
  // the largest pull is at delta* = (B / (1.5 A))^2 and equals B delta* / 3.
  const double kc = 2e4;
  const auto law = make<HertzMindlin>({{"youngs_modulus", num(kE)},
                                       {"poisson_ratio", num(kNu)},
                                       {"restitution", num(0.5)},
                                       {"friction", num(0.5)},
                                       {"cohesion", text("sjkr")},
                                       {"cohesion_energy_density", num(kc)}});
  const double Rs = kR / 2;
  const double A = 4.0 / 3.0 * law.effectiveYoung() * std::sqrt(Rs), B = 2 * kPi * kc * Rs;
  const double dStar = std::pow(B / (1.5 * A), 2);
  const double pullOff = 4 * B * B * B / (27 * A * A);
  INFO("delta* = " << dStar << " m, pull-off " << pullOff << " N");
  CHECK(rel(-restingForce(law, dStar), pullOff) < 1e-9);
  CHECK(restingForce(law, dStar * 1.01) > restingForce(law, dStar));
  CHECK(restingForce(law, dStar * 0.99) > restingForce(law, dStar));
  CHECK(restingForce(law, -1e-12) == 0); // no reach beyond contact
  CHECK(law.maxGap() == 0);
}

TEST_CASE("cohesion: capillary bridge force and rupture distance (Willett et al. 2000)") {
  const double gamma = 0.072, theta = 0.2, V = 1e-12, kn = 1000;
  const auto law = make<SpringDashpotFriction>({{"kn", num(kn)},
                                                {"restitution", num(0.5)},
                                                {"cohesion", text("capillary")},
                                                {"surface_tension", num(gamma)},
                                                {"contact_angle", num(theta)},
                                                {"liquid_volume", num(V)}});
  const double R = kR; // 2 R* of two equal spheres
  const double F0 = 2 * kPi * R * gamma * std::cos(theta);
  const double sc = (1 + theta / 2) * std::cbrt(V);
  CHECK(rel(law.maxGap(), sc) < 1e-12);
  // In contact: the spring minus the full bridge force.
  const double d = 1e-7;
  CHECK(rel(restingForce(law, d), kn * d - F0) < 1e-12);
  for (const double s : {1e-7, 1e-6, 1e-5, 0.5 * sc}) {
    const double S = s / 2 * std::sqrt(R / V);
    INFO("gap " << s);
    CHECK(rel(-restingForce(law, -s), F0 / (1 + 2.1 * S + 10 * S * S)) < 1e-12);
  }
  CHECK(restingForce(law, -sc * (1 - 1e-9)) < 0);
  CHECK(restingForce(law, -sc * (1 + 1e-9)) == 0);
}

TEST_CASE("cohesion: a model without its parameters is an input error") {
  CHECK_THROWS_AS(make<SpringDashpotFriction>({{"kn", num(1000.0)}, {"cohesion", text("sjkr")}}),
                  vedo::InputError);
  CHECK_THROWS_AS(
      make<SpringDashpotFriction>(
          {{"kn", num(1000.0)}, {"cohesion", text("capillary")}, {"surface_tension", num(0.07)}}),
      vedo::InputError);
}
