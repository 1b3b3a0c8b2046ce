// Head-on impact of two equal elastic spheres with the Hertz law (e = 1):
// maximum overlap, maximum force and contact duration against Hertz theory
// (within 1 %), and kinetic energy conserved to 1e-4.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("Hertz head-on impact of two equal elastic spheres") {
  const double r = 1e-3, rho = 2500, E = 5e6, nu = 0.3, v = 0.25; // each, towards the other
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double mstar = m / 2, rstar = r / 2, ystar = E / (2 * (1 - nu * nu));
  const double vrel = 2 * v;
  const double dmax = std::pow(15 * mstar * vrel * vrel / (16 * ystar * std::sqrt(rstar)), 0.4);
  const double fmax = 4.0 / 3.0 * ystar * std::sqrt(rstar) * std::pow(dmax, 1.5);
  const double tHertz = 2.868265 * std::pow(mstar * mstar / (rstar * ystar * ystar * vrel), 0.2);
  const double dt = tHertz / 4000;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 1}\n"
    << "models:\n  grain: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
    << "objects:\n  - {model: grain, position: [" << -1.0001 * r << ", 0, 0], velocity: [" << v
    << ", 0, 0]}\n"
    << "  - {model: grain, position: [" << 1.0001 * r << ", 0, 0], velocity: [" << -v
    << ", 0, 0]}\n"
    << "interactions:\n  - between: [grain, grain]\n    solver: hertz-mindlin\n"
    << "    params: {youngs_modulus: " << E << ", poisson_ratio: " << nu
    << ", restitution: 1.0, friction: 0.5}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const double ke0 = s.energies().kineticTranslational;
  double maxOverlap = 0, maxForce = 0, prevOverlap = -1, prevT = 0, tIn = -1, tOut = -1;
  const Index i = s.indexOf(1), j = s.indexOf(2);
  for (int k = 0; k < 20000 && tOut < 0; ++k) {
    s.step();
    const double overlap = 2 * r - (s.bodies.x[i] - s.bodies.x[j]).norm();
    maxOverlap = std::max(maxOverlap, overlap);
    maxForce = std::max(maxForce, s.bodies.f[i].norm());
    if (tIn < 0 && overlap > 0 && prevOverlap <= 0)
      tIn = prevT + (s.time() - prevT) * (-prevOverlap) / (overlap - prevOverlap);
    if (tIn >= 0 && overlap <= 0 && prevOverlap > 0)
      tOut = prevT + (s.time() - prevT) * prevOverlap / (prevOverlap - overlap);
    prevOverlap = overlap;
    prevT = s.time();
  }
  REQUIRE(tOut > 0);
  CHECK(maxOverlap == Approx(dmax).epsilon(0.01));
  CHECK(maxForce == Approx(fmax).epsilon(0.01));
  CHECK(tOut - tIn == Approx(tHertz).epsilon(0.01));
  s.step(); // fully separated now
  CHECK(std::abs(s.energies().kineticTranslational - ke0) / ke0 < 1e-4);
}
