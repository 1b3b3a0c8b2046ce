// Whole scenarios (spheres, walls, contact-laws plugins) on the rounded plate
// and the plate with a hole, linear law: a sphere resting on a face, on a
// rounded edge and on a hole's face settles at m g / kn within 1 % (Hertz on
// the rounded edge: at the Hertz overlap, within 1 %); a sphere
// wider than the hole, seated on its rim, where the two rim points each
// carry kn delta cos(theta), at 2 kn delta cos(theta) = m g within 1 %; a
// smaller one falls through; a mobile rounded plate or plate with a hole
// resting on four fixed spheres stays level with each carrying a quarter of
// its weight.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {
const double g = 9.81, r = 0.01, rho = 2500, m = 4.0 / 3.0 * M_PI * r * r * r * rho, kn = 1e4;

std::string vec(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

std::string linear(double friction) {
  std::ostringstream s;
  s << "    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kn << ", damping_ratio: 0.5, friction: " << friction << "}\n";
  return s.str();
}

// A sphere (id 1, at `start`) and a fixed wall (id 2, model text `wall`, at
// the origin with `orientation`), by default with a linear law with damping
// and friction.
std::string sphereOnWall(const std::string& wall, const std::string& orientation, const Vec3& start,
                         double sphereRadius = r, const std::string& law = linear(0.3)) {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: 2.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  ball: {shape: sphere, radius: " << sphereRadius << ", density: " << rho << "}\n"
    << "  wall: {" << wall << ", density: 7800, behavior: fixed}\n"
    << "objects:\n  - {model: ball, id: 1, position: " << vec(start) << "}\n"
    << "  - {model: wall, id: 2, position: [0, 0, 0], orientation: " << orientation << "}\n"
    << "interactions:\n  - between: [ball, wall]\n"
    << law;
  return y.str();
}

const std::string level = "[1, 0, 0, 0]";
// Turned 90 degrees about y: local z along world x, local x along world -z,
// so the plate stands on edge with its local -x edge on top.
const std::string onEdge = "[0.70710678118654757, 0, 0.70710678118654757, 0]";

Vec3 restingCentre(Simulation& s, double tEnd) {
  while (s.time() < tEnd) s.step();
  CHECK(s.bodies.v[s.indexOf(1)].norm() < 1e-6);
  return s.bodies.x[s.indexOf(1)];
}

const std::string rounded =
    "shape: rounded-plate, half_length_x: 0.03, half_length_y: 0.04, radius: 0.004";
const std::string holed =
    "shape: plate-with-hole, half_length_x: 0.03, half_length_y: 0.03, hole_radius: 0.006";
} // namespace

TEST_CASE("walls: a sphere resting on a rounded plate's face settles at m g / kn") {
  const double delta = m * g / kn;
  Assembly a = test::harness().assemble(
      sphereOnWall(rounded, level, Vec3(0.01, -0.02, 0.004 + r - 0.9 * delta)));
  const Vec3 x = restingCentre(*a.simulation, 0.1);
  CHECK(0.004 + r - x.z() == Approx(delta).epsilon(0.01));
}

TEST_CASE("walls: a sphere resting on a rounded plate's rounded edge settles at m g / kn") {
  const double delta = m * g / kn;
  // The top edge: a half cylinder of radius 0.004 about the world-y line at
  // z = 0.03 in the plate's plane x = 0.
  Assembly a = test::harness().assemble(
      sphereOnWall(rounded, onEdge, Vec3(0, 0.01, 0.03 + 0.004 + r - 0.9 * delta)));
  const Vec3 x = restingCentre(*a.simulation, 0.1);
  CHECK(std::abs(x.x()) < 1e-9); // balanced on the edge's crest
  CHECK(0.004 + r - std::hypot(x.x(), x.z() - 0.03) == Approx(delta).epsilon(0.01));
}

TEST_CASE(
    "walls: hertz-mindlin on a rounded edge settles at the Hertz overlap, R* = r rho / (r + rho)") {
  const double edge = 0.004, E = 5e6, nu = 0.3, yStar = E / (2 * (1 - nu * nu));
  const double rStar = r * edge / (r + edge);
  const double delta = std::pow(3 * m * g / (4 * yStar * std::sqrt(rStar)), 2.0 / 3.0);
  const std::string hertz = "    solver: hertz-mindlin\n"
                            "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, "
                            "restitution: 0.3, friction: 0.3}\n";
  Assembly a = test::harness().assemble(
      sphereOnWall(rounded, onEdge, Vec3(0, 0.01, 0.03 + edge + r - 0.9 * delta), r, hertz));
  const Vec3 x = restingCentre(*a.simulation, 0.15);
  CHECK(edge + r - std::hypot(x.x(), x.z() - 0.03) == Approx(delta).epsilon(0.01));
}

TEST_CASE("walls: a sphere resting on a plate with a hole, beside the hole, settles at m g / kn") {
  const double delta = m * g / kn;
  Assembly a =
      test::harness().assemble(sphereOnWall(holed, level, Vec3(0.018, 0.0, r - 0.9 * delta)));
  const Vec3 x = restingCentre(*a.simulation, 0.1);
  CHECK(r - x.z() == Approx(delta).epsilon(0.01));
}

TEST_CASE("walls: a sphere seated on the rim of a hole settles where two rim points hold it") {
  // Rim circle of radius R in the plane z = 0; the centre at height z on the
  // axis is d = sqrt(R^2 + z^2) from every rim point; each of the two points
  // carries kn (r - d) along a normal whose vertical part is z / d.
  const double R = 0.006;
  double delta = m * g / (2 * kn); // fixed point of 2 kn delta z / d = m g
  for (int it = 0; it < 100; ++it) {
    const double d = r - delta, z = std::sqrt(d * d - R * R);
    delta = m * g * d / (2 * kn * z);
  }
  const double d = r - delta, zRest = std::sqrt(d * d - R * R);
  // Frictionless: the rim's normals are inclined, so with friction the
  // tangential springs loaded while the sphere sinks in would carry part of
  // the weight (about 5 % here) and the normal springs less.
  Assembly a = test::harness().assemble(
      sphereOnWall(holed, level, Vec3(0, 0, zRest + 0.5 * delta), r, linear(0.0)));
  const Vec3 x = restingCentre(*a.simulation, 0.1);
  CHECK(std::hypot(x.x(), x.y()) < 1e-9);
  CHECK(r - std::hypot(R, x.z()) == Approx(delta).epsilon(0.01));
}

TEST_CASE("walls: a sphere narrower than the hole falls through, a wider one stays on the rim") {
  // Dropped 1 cm above the plate, off the axis: the narrow one (radius 4 mm
  // in a 6 mm hole) by 1 mm, the wide one by 2 mm, so that it lands on the
  // rim on one side and rolls into the seat.
  const double R = 0.006;
  {
    Assembly a =
        test::harness().assemble(sphereOnWall(holed, level, Vec3(R / 3, 0, 0.01 + 0.005), 0.005));
    Simulation& s = *a.simulation;
    while (s.time() < 0.15) s.step();
    CHECK(s.bodies.x[s.indexOf(1)].z() < -0.05); // well below the plate, still falling
  }
  {
    Assembly a = test::harness().assemble(sphereOnWall(holed, level, Vec3(R / 3, 0, 0.01 + r)));
    Simulation& s = *a.simulation;
    while (s.time() < 0.4) s.step();
    const Vec3 x = s.bodies.x[s.indexOf(1)];
    INFO("centre " << x.transpose());
    CHECK(std::hypot(x.x(), x.y()) < R / 3);
    CHECK(x.z() > 0.5 * std::sqrt(r * r - R * R));
    CHECK(s.bodies.v[s.indexOf(1)].norm() < 1e-3);
  }
}

TEST_CASE("walls: a mobile rounded plate and plate with a hole rest level on four spheres") {
  for (const std::string& shape :
       {std::string("shape: rounded-plate, half_length_x: 0.03, half_length_y: 0.03, "
                    "radius: 0.003"),
        std::string("shape: plate-with-hole, half_length_x: 0.03, half_length_y: 0.03, "
                    "hole_radius: 0.01, thickness: 0.006")}) {
    INFO(shape);
    std::ostringstream y;
    y.precision(17);
    y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
      << "system: {dt: 2.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
      << "models:\n  post: {shape: sphere, radius: 0.005, density: 7800, behavior: fixed}\n"
      << "  tray: {" << shape << ", density: " << rho << "}\n"
      << "objects:\n";
    for (int c = 0; c < 4; ++c)
      y << "  - {model: post, position: [" << (c & 1 ? 0.02 : -0.02) << ", "
        << (c & 2 ? 0.02 : -0.02) << ", 0]}\n";
    y << "  - {model: tray, id: 9, position: [0, 0, 0.0085], orientation: [0.99995, 0.01, 0, "
         "0]}\n"
      << "interactions:\n  - between: [post, tray]\n    solver: spring-dashpot-friction\n"
      << "    params: {kn: " << kn << ", damping_ratio: 0.5, friction: 0.3}\n";
    Assembly a = test::harness().assemble(y.str());
    Simulation& s = *a.simulation;
    const Index b = s.indexOf(9);
    const double delta = s.bodies.mass[b] * g / (4 * kn);
    while (s.time() < 0.3) s.step();
    const Vec3 normal = s.bodies.q[b] * Vec3::UnitZ();
    INFO("normal " << normal.transpose() << " centre " << s.bodies.x[b].transpose());
    CHECK(s.bodies.v[b].norm() < 1e-6);
    CHECK(s.bodies.w[b].norm() < 1e-4);
    // The underside is 0.003 below the centre; level, so each post's
    // overlap is the same (within 1 % of delta between corners).
    CHECK(std::abs(normal.x()) * 0.04 < 0.01 * delta);
    CHECK(std::abs(normal.y()) * 0.04 < 0.01 * delta);
    CHECK(0.005 + 0.003 - s.bodies.x[b].z() == Approx(delta).epsilon(0.01));
  }
}
