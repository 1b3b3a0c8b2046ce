// Rolling resistance: a sphere rolling without slip on a plane under a
// constant rolling torque M = mu_r R F_n (F_n = m g) decelerates at
// a = M / (R (m + I / R^2)) = 5/7 mu_r g, so it stops after
// s = v0^2 / (2 a) = 7 v0^2 / (10 mu_r g) (within 1 %; the lever arm of the
// tangential force is R - delta / 2, delta / R ~ 1e-4 here).
#include "HertzMindlin.hpp"
#include "LawTestKit.hpp"
#include "SpringDashpotFriction.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::HertzMindlin;
using vedo::laws::SpringDashpotFriction;

namespace {

constexpr double kG = 9.81, kMuR = 0.1, kV0 = 0.05;

// Rolls the sphere from pure rolling at v0 along x; returns the distance
// covered once it has stopped (twice the closed-form stopping time).
// delta0: the resting overlap, so that the sphere starts in equilibrium.
double rollingDistance(const vedo::ImpactSolver& law, double delta0) {
  MiniWorld w(law, 1e-5);
  w.gravity = Vec3(0, 0, -kG);
  const Index s = w.addSphere(Vec3(0, 0, kR - delta0), Vec3(kV0, 0, 0));
  w.b.w[s] = Vec3(0, kV0 / kR, 0); // v + w x (-R z) = 0
  w.addFloor();
  w.finalize();
  const double tStop = kV0 / (5.0 / 7.0 * kMuR * kG);
  const int n = int(2 * tStop / w.dt);
  for (int k = 0; k < n; ++k) w.step();
  INFO("v = " << w.b.v[s].x() << " m/s after " << 2 * tStop << " s");
  CHECK(std::abs(w.b.v[s].x()) < 1e-3 * kV0);
  return w.b.x[s].x();
}

} // namespace

TEST_CASE("rolling: constant torque stops a rolling sphere after 7 v0^2 / (10 mu_r g)") {
  const double s = 7 * kV0 * kV0 / (10 * kMuR * kG);
  SECTION("spring-dashpot-friction") {
    const double kn = 1000;
    const auto law = make<SpringDashpotFriction>({{"kn", num(kn)},
                                                  {"restitution", num(0.5)},
                                                  {"friction", num(0.5)},
                                                  {"rolling", text("constant")},
                                                  {"rolling_friction", num(kMuR)}});
    CHECK(std::abs(rollingDistance(law, sphereMass() * kG / kn) - s) / s < 0.01);
  }
  SECTION("spring-dashpot-friction, epsd (fully mobilised while rolling)") {
    const double kn = 1000;
    const auto law = make<SpringDashpotFriction>({{"kn", num(kn)},
                                                  {"restitution", num(0.5)},
                                                  {"friction", num(0.5)},
                                                  {"rolling", text("epsd")},
                                                  {"rolling_friction", num(kMuR)}});
    CHECK(law.stateSize() == 6);
    CHECK(std::abs(rollingDistance(law, sphereMass() * kG / kn) - s) / s < 0.01);
  }
  SECTION("hertz-mindlin") {
    const auto law = make<HertzMindlin>({{"youngs_modulus", num(kE)},
                                         {"poisson_ratio", num(kNu)},
                                         {"restitution", num(0.5)},
                                         {"friction", num(0.5)},
                                         {"rolling", text("constant")},
                                         {"rolling_friction", num(kMuR)}});
    // m g = 4/3 Y* sqrt(R) delta^1.5
    const double d0 =
        std::pow(sphereMass() * kG / (4.0 / 3.0 * law.effectiveYoung() * std::sqrt(kR)), 2.0 / 3.0);
    CHECK(std::abs(rollingDistance(law, d0) - s) / s < 0.01);
  }
}

TEST_CASE("rolling: a law without rolling resistance keeps the couple zero and 3 doubles") {
  const auto law = make<HertzMindlin>({{"youngs_modulus", num(kE)},
                                       {"poisson_ratio", num(kNu)},
                                       {"restitution", num(0.5)},
                                       {"friction", num(0.5)}});
  CHECK(law.stateSize() == 3);
  const auto withR = make<HertzMindlin>({{"youngs_modulus", num(kE)},
                                         {"poisson_ratio", num(kNu)},
                                         {"restitution", num(0.5)},
                                         {"friction", num(0.5)},
                                         {"rolling", text("epsd")},
                                         {"rolling_friction", num(0.1)}});
  CHECK(withR.stateSize() == 6);
}

TEST_CASE("rolling: rolling without rolling_friction is an input error") {
  CHECK_THROWS_AS(make<SpringDashpotFriction>({{"kn", num(1000.0)}, {"rolling", text("constant")}}),
                  vedo::InputError);
}
