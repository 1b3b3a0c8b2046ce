// Friction: a sphere sliding on a bound floor is braked by mu (m g + F_b)
// (the binding presses it on) until it rolls at 5/7 v0, the tangential force
// sitting on the Coulomb cap of the contact's spring-dashpot force meanwhile.
#include "BindingSpringDashpotFriction.hpp"
#include "TwoBodyKit.hpp"
#include <catch2/catch.hpp>

using namespace kit;
using vedo::concrete::BindingSpringDashpotFriction;

TEST_CASE("friction: sliding time and rolling speed under binding") {
  const double kn = 5.0e3, mu = 0.3, v0 = 0.1, g = 9.81;
  const double fb = GENERATE(0.0, 1.0e-2);
  const auto l = make<BindingSpringDashpotFriction>({{"kn", num(kn)},
                                                     {"restitution", num(0.5)},
                                                     {"friction", num(mu)},
                                                     {"binding_force", num(fb)},
                                                     {"capture_distance", num(2e-4)}});
  const double m = sphereMass(), load = m * g + fb;
  TwoBodies w(l, 1e-6, true);
  w.b.x[0] = Vec3(0, 0, kR - load / kn);
  w.b.v[0] = Vec3(v0, 0, 0);
  w.external[0] = Vec3(0, 0, -m * g);
  w.forces();
  const double tSlide = 2 * v0 * m / (7 * mu * load);
  bool capped = true;
  double tRoll = -1;
  while (w.t < 3 * tSlide) {
    w.step();
    REQUIRE(w.live);
    const vedo::Contact& c = w.last;
    const double fn = c.force.dot(c.n) + fb; // the spring-dashpot part
    const double ft = (c.force - c.force.dot(c.n) * c.n).norm();
    if (tRoll < 0) {
      if (std::abs(w.b.v[0].x() - w.b.w[0].y() * kR) < 1e-3 * v0)
        tRoll = w.t;
      else
        capped = capped && std::abs(ft - mu * fn) < 1e-9 + 1e-6 * mu * fn;
    }
  }
  INFO("F_b = " << fb << ", sliding time " << tRoll << " vs " << tSlide);
  CHECK(capped);
  CHECK(std::abs(tRoll - tSlide) < 0.02 * tSlide);
  CHECK(std::abs(w.b.v[0].x() - 5.0 / 7.0 * v0) < 0.005 * v0);
}
