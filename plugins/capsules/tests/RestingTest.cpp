// Whole scenarios (spheres, capsules, contact-laws plugins): a sphere resting
// on a capsule's side or end settles at the overlap its weight and the
// law's stiffness predict (linear: m g / kn within 1 %; Hertz:
// (3 m g / (4 Y* sqrt(R*)))^(2/3) within 1 %), and a tilted mobile capsule
// dropped across two fixed ones comes to rest on both, sharing its weight.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {
Assembly load(const std::string& yaml) {
  static bool loaded = false;
  if (!loaded) {
    test::harness().loader().load("capsules", SourceLoc{"test", 0, 0});
    loaded = true;
  }
  return test::harness().assemble(yaml);
}

const double g = 9.81, r = 0.01, rho = 2500, m = 4.0 / 3.0 * M_PI * r * r * r * rho;
const double R = 0.02, L = 0.05, kn = 1e4;

// A sphere (id 1) above a fixed capsule (id 2) whose axis is `axis`, centre at
// the origin; the sphere starts at `start` with zero velocity.
std::string sphereOnCapsule(const Vec3& axis, const Vec3& start, const std::string& law) {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, capsules, contact-laws]\n"
    << "system: {dt: 2.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  ball: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
    << "  post: {shape: capsule, radius: " << R << ", half_length: " << L
    << ", density: 7800, behavior: fixed}\n"
    << "objects:\n  - {model: ball, id: 1, position: [" << start.x() << ", " << start.y() << ", "
    << start.z() << "]}\n"
    << "  - {model: post, id: 2, position: [0, 0, 0], axis: [" << axis.x() << ", " << axis.y()
    << ", " << axis.z() << "]}\n"
    << "interactions:\n  - between: [ball, post]\n"
    << law;
  return y.str();
}

const std::string linear = "    solver: spring-dashpot-friction\n"
                           "    params: {kn: 1.0e4, damping_ratio: 0.5, friction: 0.3}\n";

// Runs until t_end and returns the sphere's surface overlap with the capsule
// (its centre's distance to the axis segment, from the scenario's geometry).
double restingOverlap(Simulation& s, const Vec3& axis, double tEnd) {
  while (s.time() < tEnd) s.step();
  const Vec3 x = s.bodies.x[s.indexOf(1)];
  const Scalar along = std::max(-L, std::min(L, x.dot(axis)));
  CHECK(s.bodies.v[s.indexOf(1)].norm() < 1e-6);
  return r + R - (x - along * axis).norm();
}
} // namespace

TEST_CASE("capsules: a sphere resting on a capsule's side settles at m g / kn") {
  const Vec3 axis(1, 0, 0);
  // Off the middle of the side, started 10 % of the expected overlap high.
  const double delta = m * g / kn;
  Assembly a = load(sphereOnCapsule(axis, Vec3(0.02, 0, R + r - 0.9 * delta), linear));
  const double overlap = restingOverlap(*a.simulation, axis, 0.1);
  CHECK(overlap == Approx(delta).epsilon(0.01));
}

TEST_CASE("capsules: a sphere resting on a capsule's hemispherical end settles at m g / kn") {
  const Vec3 axis(0, 0, 1);
  const double delta = m * g / kn;
  Assembly a = load(sphereOnCapsule(axis, Vec3(0, 0, L + R + r - 0.9 * delta), linear));
  const double overlap = restingOverlap(*a.simulation, axis, 0.1);
  CHECK(overlap == Approx(delta).epsilon(0.01));
}

TEST_CASE("capsules: hertz-mindlin on a capsule's side settles at the Hertz overlap") {
  const Vec3 axis(0, 1, 0);
  const double E = 5e6, nu = 0.3, yStar = E / (2 * (1 - nu * nu));
  const double rStar = r * R / (r + R);
  const double delta = std::pow(3 * m * g / (4 * yStar * std::sqrt(rStar)), 2.0 / 3.0);
  const std::string hertz = "    solver: hertz-mindlin\n"
                            "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, "
                            "restitution: 0.3, friction: 0.3}\n";
  Assembly a = load(sphereOnCapsule(axis, Vec3(0, -0.01, R + r - 0.9 * delta), hertz));
  const double overlap = restingOverlap(*a.simulation, axis, 0.15);
  CHECK(overlap == Approx(delta).epsilon(0.01));
}

TEST_CASE("capsules: a tilted capsule dropped across two fixed ones levels out on both") {
  // Bar (mobile, along x) across two rails (fixed, along y, at x = +-0.03).
  const double rb = 0.01, lb = 0.04, rr = 0.01, lr = 0.05;
  const double mb = rho * (M_PI * rb * rb * 2 * lb + 4.0 / 3.0 * M_PI * rb * rb * rb);
  const double delta = mb * g / (2 * kn);
  const double tilt = 0.02; // about y: the +x end starts higher
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [capsules, contact-laws]\n"
    << "system: {dt: 2.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  bar: {shape: capsule, radius: " << rb << ", half_length: " << lb
    << ", density: " << rho << "}\n"
    << "  rail: {shape: capsule, radius: " << rr << ", half_length: " << lr
    << ", density: 7800, behavior: fixed}\n"
    << "objects:\n  - {model: bar, id: 1, position: [0, 0.01, " << rb + rr + 0.001 << "], axis: ["
    << std::cos(tilt) << ", 0, " << std::sin(tilt) << "]}\n"
    << "  - {model: rail, id: 2, position: [-0.03, 0, 0], axis: [0, 1, 0]}\n"
    << "  - {model: rail, id: 3, position: [0.03, 0, 0], axis: [0, 1, 0]}\n"
    << "interactions:\n  - between: [bar, rail]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, damping_ratio: 0.5, friction: 0.3}\n";
  Assembly a = load(y.str());
  Simulation& s = *a.simulation;
  while (s.time() < 0.4) s.step();
  const Index b = s.indexOf(1);
  const Vec3 axis = s.bodies.q[b] * Vec3::UnitZ();
  INFO("axis " << axis.transpose() << " centre " << s.bodies.x[b].transpose());
  CHECK(s.bodies.v[b].norm() < 1e-6);
  CHECK(s.bodies.w[b].norm() < 1e-4);
  // Each rail's overlap: the radii less the height of the bar's axis where
  // it crosses the rail (both axes horizontal, so their distance is
  // vertical). Friction may lock a little of the landing's asymmetry in, so
  // the pair shares the weight (their mean is m g / 2 kn within 1 %) and
  // each is within 5 %.
  double sum = 0;
  for (double xr : {-0.03, 0.03}) {
    const Vec3 over = s.bodies.x[b] + (xr - s.bodies.x[b].x()) / axis.x() * axis;
    const double overlap = rb + rr - over.z();
    CHECK(overlap == Approx(delta).epsilon(0.05));
    sum += overlap;
  }
  CHECK(sum / 2 == Approx(delta).epsilon(0.01));
}
