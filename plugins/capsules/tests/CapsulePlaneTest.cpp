// A capsule on the walls plugin's plane (linear spring-dashpot, no
// friction): lying flat it rests on two points, one under each end, each
// carrying half its weight, at the overlap m g / (2 kn) (statics, 1e-9), with
// no torque; standing on an end it rests on one at m g / kn.
#include "Harness.hpp"
#include "vedo/Simulation.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {
const double g = 9.81, R = 0.01, L = 0.03, rho = 2500, kn = 1e4;
const double m = rho * (M_PI * R * R * 2 * L + 4.0 / 3.0 * M_PI * R * R * R);

Simulation& settle(Assembly& a, const std::string& axis, double z) {
  static bool loaded = false;
  if (!loaded) {
    test::harness().loader().load("capsules", SourceLoc{"test", 0, 0});
    loaded = true;
  }
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, capsules, contact-laws]\n"
    << "system: {dt: 2.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  rod: {shape: capsule, radius: " << R << ", half_length: " << L
    << ", density: " << rho << "}\n"
    << "  floor: {shape: plane, density: 0, behavior: fixed}\n"
    << "objects:\n  - {model: rod, id: 1, position: [0.01, 0.02, " << z << "], axis: " << axis
    << "}\n"
    << "  - {model: floor, id: 2, position: [0, 0, 0]}\n"
    << "interactions:\n  - between: [rod, floor]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kn << ", damping_ratio: 0.7, friction: 0}\n";
  a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  s.setContactCapture(true);
  while (s.time() < 0.3) s.step();
  return s;
}
} // namespace

TEST_CASE("capsules: a capsule lying on a plane rests on both ends with half its weight each") {
  Assembly a;
  Simulation& s = settle(a, "[1, 0, 0]", R + 0.002);
  const double delta = m * g / (2 * kn);
  const Index k = s.indexOf(1);
  CHECK(s.bodies.x[k].z() == Approx(R - delta).epsilon(1e-9));
  CHECK(s.bodies.w[k].norm() < 1e-9);
  const auto& c = s.capturedContacts();
  REQUIRE(c.size() == 2);
  for (const ContactSample& cs : c) CHECK(cs.force.z() == Approx(m * g / 2).epsilon(1e-9));
  // Under the two ends.
  CHECK(std::abs(c[0].point.x() - c[1].point.x()) == Approx(2 * L).epsilon(1e-9));
  CHECK(0.5 * (c[0].point.x() + c[1].point.x()) == Approx(s.bodies.x[k].x()).epsilon(1e-9));
}

TEST_CASE("capsules: a capsule standing on a plane rests on its lower end") {
  Assembly a;
  Simulation& s = settle(a, "[0, 0, 1]", L + R + 0.002);
  const double delta = m * g / kn;
  CHECK(s.bodies.x[s.indexOf(1)].z() == Approx(L + R - delta).epsilon(1e-9));
  REQUIRE(s.capturedContacts().size() == 1);
  CHECK(s.capturedContacts()[0].force.z() == Approx(m * g).epsilon(1e-9));
}
