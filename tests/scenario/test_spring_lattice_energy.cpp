// An undamped lattice of two-way springs conserves its total energy over 1e5
// steps within the velocity-Verlet bound (omega_max dt)^2 / 4, without drift.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

using namespace vedo;

TEST_CASE("undamped two-way spring lattice conserves energy") {
  const double r = 0.15, rho = 1000, k = 100, a = 0.3;
  const double m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double omegaMax = 2 * std::sqrt(k / m); // a chain's highest mode
  const double dt = 0.1 / omegaMax;
  const double bound = std::pow(omegaMax * dt, 2) / 4;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: " << 1e5 * dt << "}\n"
    << "models:\n  node: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
    << "objects:\n  - lattice: {model: node, type: sc, origin: [0, 0, 0], spacing: " << a
    << ", count: [10, 10, 1]}\n"
    << "interactions:\n  - between: [node, node]\n    solver: two-way-spring\n"
    << "    bonds: initial-neighbours\n    params: {k: " << k << "}\n";
  Assembly as = test::harness().assemble(y.str());
  Simulation& s = *as.simulation;
  REQUIRE(s.pairCount() == 2 * 10 * 9); // nearest neighbours only
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01(0, 1);
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    s.bodies.v[i] = 0.01 * Vec3(n01(rng), n01(rng), 0); // in-plane: springs carry it all
  s.computeImpacts();
  const double e0 = s.energies().total();
  REQUIRE(e0 > 0);
  double worst = 0, early = 0, late = 0;
  const int steps = 100000, window = 10000;
  for (int t = 0; t < steps; ++t) {
    s.step();
    const double e = s.energies().total();
    worst = std::max(worst, std::abs(e - e0) / e0);
    if (t < window) early += e / window;
    if (t >= steps - window) late += e / window;
  }
  INFO("bound " << bound << ", worst " << worst);
  CHECK(worst < bound);
  CHECK(std::abs(late - early) / e0 < 0.1 * bound); // no drift
}
