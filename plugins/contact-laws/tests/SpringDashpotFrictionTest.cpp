#include "SpringDashpotFriction.hpp"
#include "LawTestKit.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::SpringDashpotFriction;

namespace {

constexpr double kKn = 1.0e3;

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

struct Impact {
  double e;        // rebound / approach speed along the normal
  double duration; // time with a contact record
  double minForce; // smallest normal force seen
};

// Head-on impact without gravity: a sphere on the floor, or two equal spheres.
Impact impact(const SpringDashpotFriction& law, bool pair, double dt = 2e-8) {
  const double v0 = 0.5;
  MiniWorld w(law, dt);
  if (pair) {
    w.addSphere(Vec3(-kR - 1e-8, 0, 0), Vec3(v0 / 2, 0, 0));
    w.addSphere(Vec3(kR + 1e-8, 0, 0), Vec3(-v0 / 2, 0, 0));
  } else {
    w.addSphere(Vec3(0, 0, kR + 1e-8), Vec3(0, 0, -v0));
    w.addFloor();
  }
  w.finalize();
  Impact r{0, 0, 1e300};
  int steps = 0;
  bool touched = false;
  while (!(touched && w.contacts.empty())) {
    w.step();
    if (!w.contacts.empty()) {
      touched = true;
      ++steps;
      r.minForce = std::min(r.minForce, w.contacts[0].force.dot(w.contacts[0].n));
    }
    REQUIRE(w.t < 1e-2);
  }
  r.duration = steps * dt;
  r.e = pair ? (w.b.v[1].x() - w.b.v[0].x()) / v0 : w.b.v[0].z() / v0;
  return r;
}

double restitutionOfRatio(double zeta) {
  return std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
}

} // namespace

TEST_CASE("spring-dashpot-friction: parameters and defaults") {
  SECTION("restitution sets the damping ratio, kt defaults to 2/7 kn") {
    const auto law = make<SpringDashpotFriction>({{"kn", num(kKn)}, {"restitution", num(0.5)}});
    CHECK(rel(law.normalDampingRatio(), 0.21545376196624681) < 1e-14);
    CHECK(law.tangentialDampingRatio() == law.normalDampingRatio());
    CHECK(rel(law.tangentialStiffness(), 2.0 / 7.0 * kKn) < 1e-15);
  }
  SECTION("damping ratio and tangential values given directly") {
    const auto law = make<SpringDashpotFriction>({{"kn", num(kKn)},
                                                  {"damping_ratio", num(0.1)},
                                                  {"kt", num(123.0)},
                                                  {"tangential_damping_ratio", num(0.05)}});
    CHECK(law.normalDampingRatio() == 0.1);
    CHECK(law.tangentialDampingRatio() == 0.05);
    CHECK(law.tangentialStiffness() == 123.0);
  }
  SECTION("no damping given: elastic") {
    const auto law = make<SpringDashpotFriction>({{"kn", num(kKn)}});
    CHECK(law.normalDampingRatio() == 0);
  }
  SECTION("restitution and damping ratio together are refused") {
    CHECK_THROWS_AS(make<SpringDashpotFriction>(
                        {{"kn", num(kKn)}, {"restitution", num(0.5)}, {"damping_ratio", num(0.1)}}),
                    vedo::InputError);
  }
  SECTION("kn is required and positive") {
    CHECK_THROWS_AS(make<SpringDashpotFriction>({}), vedo::InputError);
    CHECK_THROWS_AS(make<SpringDashpotFriction>({{"kn", num(0.0)}}), vedo::InputError);
    CHECK_THROWS_AS(make<SpringDashpotFriction>({{"kn", num(kKn)}, {"restitution", num(0.0)}}),
                    vedo::InputError);
  }
}

TEST_CASE("spring-dashpot-friction: restitution and contact time of a linear impact") {
  const double e = GENERATE(0.3, 0.5, 0.8, 0.95);
  const auto law = make<SpringDashpotFriction>({{"kn", num(kKn)}, {"restitution", num(e)}});
  const double zeta = law.normalDampingRatio();
  CHECK(rel(restitutionOfRatio(zeta), e) < 1e-12);
  for (bool pair : {false, true}) {
    INFO("e = " << e << (pair ? ", two spheres" : ", sphere on the floor"));
    const double ms = pair ? sphereMass() / 2 : sphereMass();
    const double omegaD = std::sqrt(kKn / ms) * std::sqrt(1 - zeta * zeta);
    const Impact r = impact(law, pair);
    CHECK(std::abs(r.e - e) < 0.002);
    CHECK(rel(r.duration, kPi / omegaD) < 0.01);
    CHECK(r.minForce < 0); // without clamping the end of the contact pulls slightly
  }
}

TEST_CASE("spring-dashpot-friction: mean-mass damping (original VEDO convention)") {
  const double e = 0.5;
  const auto law = make<SpringDashpotFriction>(
      {{"kn", num(kKn)}, {"restitution", num(e)}, {"damping_mass", text("mean")}});
  // Equal spheres: the mean mass is 2 m*, so the effective ratio is sqrt(2) zeta.
  const double eff = restitutionOfRatio(std::sqrt(2.0) * law.normalDampingRatio());
  CHECK(std::abs(impact(law, true).e - eff) < 0.002);
  CHECK(std::abs(eff - e) > 0.1);
  // Against the floor the mean mass is the sphere's: e is exact again.
  CHECK(std::abs(impact(law, false).e - e) < 0.002);
}

TEST_CASE("spring-dashpot-friction: no_tension clamps and raises the restitution") {
  // Why no_tension is off by default: with clamping the contact ends when the
  // force vanishes, before the overlap does, and e is no longer the input.
  // Schwager & Poeschel (PRE 78, 051304, 2008) give the clamped value.
  const double e = GENERATE(0.3, 0.5, 0.8);
  const auto law = make<SpringDashpotFriction>(
      {{"kn", num(kKn)}, {"restitution", num(e)}, {"no_tension", text("true")}});
  const double ms = sphereMass();
  const double w0 = std::sqrt(kKn / ms), beta = law.normalDampingRatio() * w0;
  const double w = std::sqrt(w0 * w0 - beta * beta);
  const double clamped =
      std::exp(-beta / w * (kPi - std::atan(2 * beta * w / (w * w - beta * beta))));
  const Impact r = impact(law, false);
  INFO("e = " << e << ", clamped theory " << clamped);
  CHECK(r.minForce >= 0);
  CHECK(std::abs(r.e - clamped) < 0.002);
  CHECK(r.e - e > 0.005);
}

TEST_CASE("spring-dashpot-friction: a sliding sphere rolls at 5/7 v0") {
  const double mu = 0.3, v0 = 0.1, g = 9.81;
  const auto law = make<SpringDashpotFriction>(
      {{"kn", num(kKn)}, {"restitution", num(0.5)}, {"friction", num(mu)}});
  const double m = sphereMass();
  MiniWorld w(law, 1e-6);
  w.gravity = Vec3(0, 0, -g);
  w.addSphere(Vec3(0, 0, kR - m * g / kKn), Vec3(v0, 0, 0));
  w.addFloor();
  w.finalize();
  bool capped = true;
  const int n = int(4 * 2 * v0 / (7 * mu * g) / w.dt); // 4 x the sliding time
  for (int s = 0; s < n; ++s) {
    w.step();
    REQUIRE(w.contacts.size() == 1);
    const vedo::Contact& c = w.contacts[0];
    const double fn = c.force.dot(c.n);
    capped = capped && (c.force - fn * c.n).norm() <= mu * fn * (1 + 1e-12);
  }
  CHECK(capped);
  CHECK(rel(w.b.v[0].x(), 5.0 / 7.0 * v0) < 0.005);
  CHECK(rel(w.b.w[0].y() * kR, 5.0 / 7.0 * v0) < 0.005); // rolls: w x r cancels v
}

TEST_CASE("spring-dashpot-friction: single-step forces, cap and energy") {
  const double mu = 0.4, kt = 300, dt = 1e-6;
  const auto law = make<SpringDashpotFriction>(
      {{"kn", num(kKn)}, {"kt", num(kt)}, {"damping_ratio", num(0.2)}, {"friction", num(mu)}});
  const double m = sphereMass(), delta = 1e-5;
  MiniWorld w(law, dt);
  w.addSphere(Vec3(0, 0, kR - delta), Vec3(0.01, 0, -0.02));
  w.addFloor();
  w.pairs.emplace_back(0, 1);
  const double gn = 2 * 0.2 * std::sqrt(m * kKn), gt = 2 * 0.2 * std::sqrt(m * kt);

  SECTION("sticking: spring plus dashpot, history in the tangent plane") {
    w.state = {1e-6, 0, 5e-7}; // the normal part must be projected away
    vedo::Contact c = w.geometry(0);
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, w.state.data(), tot);
    const double xi = 1e-6 + 0.01 * dt;
    CHECK(rel(c.force.z(), kKn * delta + gn * 0.02) < 1e-12);
    CHECK(rel(c.force.x(), -kt * xi - gt * 0.01) < 1e-12);
    CHECK(w.state[2] == 0);
    CHECK(rel(w.state[0], xi) < 1e-12);
    CHECK(rel(tot.elasticEnergy, 0.5 * kKn * delta * delta + 0.5 * kt * xi * xi) < 1e-12);
    // The dashpots, and the tangential force's work beyond the spring's gain:
    // -F_t.v_t dt - 1/2 k_t (xi^2 - (xi - v_t dt)^2) = (g_t + k_t dt / 2) v_t^2 dt.
    CHECK(rel(tot.dissipated, (gn * 0.02 * 0.02 + (gt + 0.5 * kt * dt) * 0.01 * 0.01) * dt) <
          1e-12);
    CHECK(tot.active == 1);
  }
  SECTION("sliding: |F_t| = mu F_n and kt xi matches the capped force") {
    w.state = {-1e-4, 2e-5, 0};
    vedo::Contact c = w.geometry(0);
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, w.state.data(), tot);
    const double fn = c.force.z();
    const Vec3 ft(c.force.x(), c.force.y(), 0);
    CHECK(rel(ft.norm(), mu * fn) < 1e-12);
    CHECK((kt * Vec3(w.state[0], w.state[1], w.state[2]) + ft).norm() < 1e-12 * ft.norm());
    CHECK(ft.x() > 0); // the stretched spring pulls back towards +x
    // Dissipated: the normal dashpot, and the slip: the tangential force's
    // work -F_t.v_t dt less the spring's gain from the old history.
    const Vec3 xiOld(-1e-4, 2e-5, 0), xiNew(w.state[0], w.state[1], w.state[2]);
    const double slip =
        -ft.dot(Vec3(0.01, 0, 0)) * dt - 0.5 * kt * (xiNew.squaredNorm() - xiOld.squaredNorm());
    CHECK(slip > 0);
    CHECK(rel(tot.dissipated, gn * 0.02 * 0.02 * dt + slip) < 1e-9);
  }
  SECTION("separated: nothing, history cleared") {
    w.b.x[0].z() = kR + 1e-7;
    w.state = {1, 1, 1};
    vedo::Contact c = w.geometry(0);
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, w.state.data(), tot);
    CHECK(c.force.isZero(0));
    CHECK(w.state == std::vector<double>{0, 0, 0});
    CHECK(tot.active == 0);
  }
}
