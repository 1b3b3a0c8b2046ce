// The coupling API (Simulation::setExternalLoad): a constant force and torque
// per body gives the closed-form motion, and the loads stay with their bodies
// through neighbour rebuilds and Morton re-sorting.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("coupling: external loads follow their bodies through re-sorting") {
  // 27 spheres far apart, each with its own velocity: they overtake one
  // another, so that every rebuild (skin 1 mm, a re-sort at each) renumbers them.
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres]\nsystem: {dt: 1.0e-4, end_time: 1, skin: 1.0e-3, "
       "sort_every: 1}\nmodels:\n  ball: {shape: sphere, radius: 0.01, density: 1000}\n"
       "objects:\n";
  auto v0 = [](int k) { return Vec3(0.3 * std::sin(k), 0.2 * std::cos(3 * k), 0.1 * (k % 5)); };
  auto f = [](int k) { return Vec3(1e-4 * (k % 3), -2e-4 * (k % 4), 1e-4 * (k % 7)); };
  auto tq = [](int k) { return Vec3(0, 1e-8 * k, 0); };
  for (int k = 0; k < 27; ++k)
    y << "  - {model: ball, id: " << k + 1 << ", position: [" << 0.1 * (k % 3) << ", "
      << 0.1 * (k / 3 % 3) << ", " << 0.1 * (k / 9) << "], velocity: [" << v0(k).x() << ", "
      << v0(k).y() << ", " << v0(k).z() << "]}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  std::vector<Vec3> x0(27);
  for (int k = 0; k < 27; ++k) {
    x0[std::size_t(k)] = s.bodies.x[s.indexOf(BodyId(k + 1))];
    s.setExternalLoad(BodyId(k + 1), f(k), tq(k));
  }
  const Scalar m = s.bodies.mass[0], inertia = 0.4 * m * 0.01 * 0.01;
  for (int block = 0; block < 10; ++block) {
    s.advance(97);
    s.step();
    const Scalar t = s.time();
    for (int k = 0; k < 27; ++k) {
      const Index i = s.indexOf(BodyId(k + 1));
      const Vec3 x = x0[std::size_t(k)] + v0(k) * t + 0.5 * f(k) / m * t * t;
      CHECK((s.bodies.x[i] - x).norm() < 1e-13);
      CHECK((s.bodies.v[i] - (v0(k) + f(k) / m * t)).norm() < 1e-12);
      CHECK((s.bodies.w[i] - tq(k) / inertia * t).norm() < 1e-10);
      CHECK(s.externalForce(BodyId(k + 1)) == f(k));
    }
  }
  CHECK(s.rebuilds() > 5);
  CHECK_THROWS_WITH(s.setExternalLoad(99, Vec3::Zero(), Vec3::Zero()),
                    "external load: no body has id 99");
  s.clearExternalLoads();
  CHECK_FALSE(s.hasExternalLoads());
  const Vec3 v = s.bodies.v[s.indexOf(1)];
  s.advance(10);
  CHECK((s.bodies.v[s.indexOf(1)] - v).norm() < 1e-15);
}
