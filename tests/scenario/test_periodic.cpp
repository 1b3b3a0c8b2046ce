// Periodic boundaries (issue 7): a body leaving one side enters the other
// with its velocity, and contacts across the boundary are found, so a
// compressed lattice that spans the cell stays at rest.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("periodic box: a body leaving one side enters the other") {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres]\n"
    << "system: {dt: 1.0e-3, end_time: 1, periodic: {axes: [x], lo: [0, 0, 0], hi: [0.1, 0, 0]}}\n"
    << "models:\n  bead: {shape: sphere, radius: 0.005, density: 1000}\n"
    << "objects:\n  - {model: bead, position: [0.09, 0.02, 0.03], velocity: [0.5, 0, 0]}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  s.advance(100); // 0.05 m at 0.5 m/s: from 0.09 through 0.1 to 0.04
  const Index k = s.indexOf(1);
  CHECK(s.bodies.x[k].x() == Approx(0.04).margin(1e-12));
  CHECK(s.bodies.x[k].y() == 0.02);
  CHECK(s.bodies.v[k].x() == 0.5);
}

TEST_CASE("periodic box: a compressed fcc lattice spanning the cell stays at rest") {
  // 4 x 4 x 4 fcc cells, nearest neighbours 0.999 d apart: every sphere
  // overlaps its 12 neighbours, a third of them across the boundary. By
  // symmetry the net force on each is zero, so nothing may move.
  const double d = 2.0e-3, nn = 0.999 * d, a = nn * std::sqrt(2.0), L = 4 * a;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, contact-laws]\n"
    << "system: {dt: 1.0e-6, end_time: 1, skin: 2.0e-4, periodic: {axes: [x, y, z], lo: [0, 0, "
       "0], hi: ["
    << L << ", " << L << ", " << L << "]}}\n"
    << "models:\n  grain: {shape: sphere, radius: " << d / 2 << ", density: 2500}\n"
    << "objects:\n  - lattice: {model: grain, type: fcc, origin: [" << a / 4 << ", " << a / 4
    << ", " << a / 4 << "], spacing: " << nn << ", count: [4, 4, 4]}\n"
    << "interactions:\n  - between: [grain, grain]\n    solver: hertz-mindlin\n"
    << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.45, restitution: 0.5, friction: "
       "0.5}\n";
  Assembly as = test::harness().assemble(y.str());
  Simulation& s = *as.simulation;
  const std::size_t n = s.bodies.size();
  REQUIRE(n == 4 * 4 * 4 * 4);
  std::vector<Vec3> x0(n);
  for (std::size_t k = 0; k < n; ++k) x0[k] = s.bodies.x[s.indexOf(BodyId(k + 1))];
  s.advance(500);
  CHECK(s.contactCount() == 12 * n / 2); // every neighbour, across the boundary too
  double moved = 0;
  for (std::size_t k = 0; k < n; ++k)
    moved = std::max(moved, (s.bodies.x[s.indexOf(BodyId(k + 1))] - x0[k]).norm());
  CHECK(moved < 1e-12);
}
