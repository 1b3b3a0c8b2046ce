// Energy: with F_b = 0 an impact rebounds with e; undamped, kinetic + elastic
// + dissipated (which holds the binding work) is conserved; a slow impact is
// captured, a fast one escapes having paid F_b * d_c.
#include "BindingSpringDashpotFriction.hpp"
#include "TwoBodyKit.hpp"
#include <catch2/catch.hpp>

using namespace kit;
using vedo::concrete::BindingSpringDashpotFriction;

namespace {

constexpr double kKn = 5.0e3, kFb = 1.0e-2, kCapture = 2.0e-4;

BindingSpringDashpotFriction law(double fb, double e) {
  return make<BindingSpringDashpotFriction>({{"kn", num(kKn)},
                                             {"restitution", num(e)},
                                             {"binding_force", num(fb)},
                                             {"capture_distance", num(kCapture)}});
}

// Head-on impact of two spheres at closing speed v0, run for `duration`.
TwoBodies impact(const BindingSpringDashpotFriction& l, double v0, double duration,
                 double* drift = nullptr) {
  TwoBodies w(l, 2e-7, false);
  w.b.x[0] = Vec3(kR + 1e-9, 0, 0);
  w.b.x[1] = Vec3(-kR - 1e-9, 0, 0);
  w.b.v[0] = Vec3(-v0 / 2, 0, 0);
  w.b.v[1] = Vec3(v0 / 2, 0, 0);
  w.forces();
  const double e0 = w.kinetic();
  double worst = 0;
  while (w.t < duration) {
    w.step();
    worst = std::max(worst, std::abs(w.kinetic() + w.totals.elasticEnergy + w.dissipated - e0));
  }
  if (drift) *drift = worst / e0;
  return w;
}

} // namespace

TEST_CASE("energy: without binding the restitution is e") {
  const double e = GENERATE(0.3, 0.7);
  const auto w = impact(law(0, e), 0.1, 0.02);
  const double rebound = w.b.v[0].x() - w.b.v[1].x();
  INFO("e = " << e);
  CHECK(!w.live);
  CHECK(std::abs(rebound / 0.1 - e) < 0.002);
}

TEST_CASE("energy: undamped, kinetic + elastic + dissipated is conserved") {
  // Binding potential F_b d_c = 2e-6 J; m* = 3.1e-4 kg. v0 = 0.05 m/s gives
  // 3.9e-7 J of relative kinetic energy: captured. v0 = 0.2 m/s: 6.2e-6 J: escapes.
  const double m = sphereMass(), ms = m / 2;
  SECTION("a slow impact is captured and keeps oscillating") {
    double drift = 0;
    const auto w = impact(law(kFb, 1.0), 0.05, 0.02, &drift);
    CHECK(w.live);
    CHECK(w.state[BindingSpringDashpotFriction::Bound] == 1);
    CHECK(w.gap() < kCapture);
    CHECK(drift < 1e-3);
  }
  SECTION("a fast impact escapes with the binding work taken away") {
    const double v0 = 0.2;
    double drift = 0;
    const auto w = impact(law(kFb, 1.0), v0, 0.02, &drift);
    CHECK(!w.live);
    const double vout = w.b.v[0].x() - w.b.v[1].x();
    const double expected = std::sqrt(v0 * v0 - 2 * kFb * kCapture / ms);
    CHECK(std::abs(vout - expected) < 1e-3 * expected);
    CHECK(drift < 1e-3);
  }
  SECTION("damped: a slow impact that would bounce off unbound sticks") {
    const auto unbound = impact(law(0, 0.5), 0.05, 0.02);
    const auto bound = impact(law(kFb, 0.5), 0.05, 0.02);
    CHECK(!unbound.live);
    CHECK(bound.live);
    CHECK(std::abs(bound.b.v[0].x() - bound.b.v[1].x()) < 1e-3);
    (void)m;
  }
}
