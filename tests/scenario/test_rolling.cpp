// A sphere launched sliding without spin on a plane with friction mu reaches
// pure rolling at 5/7 of its launch speed (within 0.5 %) after 2 v0/(7 mu g)
// (within 1 %).
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("sliding sphere reaches pure rolling at 5/7 v0") {
  const double r = 0.01, rho = 2500, mu = 0.3, g = 9.81, v0 = 1.0;
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double kn = 1e6, omega = std::sqrt(kn / m);
  const double dt = 0.02 / omega;
  const double z0 = r - m * g / kn; // resting overlap: no bounce at launch
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g
    << "]}]}\n"
    << "models:\n  ball: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
    << "  floor: {shape: plane, density: 0, behavior: fixed}\n"
    << "objects:\n  - {model: ball, position: [0, 0, " << z0 << "], velocity: [" << v0
    << ", 0, 0]}\n"
    << "  - {model: floor, position: [0, 0, 0]}\n"
    << "interactions:\n  - between: [ball, floor]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kn << ", damping_ratio: 0.7, friction: " << mu << "}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const Index b = s.indexOf(1);
  const double tExpect = 2 * v0 / (7 * mu * g);
  double tRoll = -1, vRoll = 0;
  while (s.time() < 2 * tExpect) {
    s.step();
    // Slip at the contact point: v + w x (-r z).
    const double slip = s.bodies.v[b].x() - r * s.bodies.w[b].y();
    if (slip < 1e-4 * v0) {
      tRoll = s.time();
      vRoll = s.bodies.v[b].x();
      break;
    }
  }
  REQUIRE(tRoll > 0);
  CHECK(vRoll == Approx(5.0 / 7.0 * v0).epsilon(0.005));
  CHECK(tRoll == Approx(tExpect).epsilon(0.01));
}
