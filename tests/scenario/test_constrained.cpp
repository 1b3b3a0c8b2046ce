// The `constrained` motion law: a loading platen on a column of spheres, and a
// piston whose axis is not the direction of gravity.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {

const char* kContact = "    solver: spring-dashpot-friction\n"
                       "    params: {kn: 1.0e5, restitution: 0.3, friction: 0.3}\n";

} // namespace

// Five spheres stacked on a fixed floor, a heavy plate on top pressed down by
// a constant external force of 20 N and spinning about its axis. At rest the
// contacts carry on the platen exactly its external force plus its weight, and
// on the floor that plus the column's weight. The platen's weak damping (its
// mass is 40 times a sphere's) decays as exp(-t / 75 ms); after 1.2 s the
// residual oscillation is far below the stated 1e-3 relative tolerance.
TEST_CASE("constrained platen: the load on a column at rest is its external force plus the "
          "weights") {
  const double r = 0.005, rho = 2500, g = 9.81, fext = 20;
  const double hx = 0.02, thick = 0.004, rhoP = 7800, spin = 3.0;
  const double ms = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double mp = 2 * hx * 2 * hx * thick * rhoP;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: 1.0e-5, end_time: 2, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  grain: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
    << "  floor: {shape: plane, behavior: fixed}\n"
    << "  platen: {shape: plate, half_length_x: " << hx << ", half_length_y: " << hx
    << ", thickness: " << thick << ", density: " << rhoP
    << ", behavior: {law: constrained, external_force: [0, 0, " << -fext << "], spin: " << spin
    << "}}\n"
    << "objects:\n"
    << "  - {model: floor, position: [0, 0, 0]}\n";
  for (int k = 0; k < 5; ++k)
    y << "  - {model: grain, position: [0, 0, " << (2 * k + 1) * r << "]}\n";
  y << "  - {model: platen, position: [0, 0, " << 10 * r + thick / 2 << "], axis: [0, 0, 1]}\n"
    << "interactions:\n"
    << "  - between: [grain, grain]\n"
    << kContact << "  - between: [grain, floor]\n"
    << kContact << "  - between: [grain, platen]\n"
    << kContact;
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const BodyId floorId = 1, platenId = 7;
  const Vec3 x0 = s.bodies.x[s.indexOf(platenId)];
  s.advance(120000); // 1.2 s
  const Index p = s.indexOf(platenId), f = s.indexOf(floorId);
  const double onPlaten = s.bodies.f[p].z();
  const double onFloor = -s.bodies.f[f].z();
  INFO("force on the platen " << onPlaten << " N, on the floor " << onFloor << " N");
  CHECK(std::abs(onPlaten - (fext + mp * g)) < 1e-3 * fext);
  CHECK(std::abs(onFloor - (fext + mp * g + 5 * ms * g)) < 1e-3 * fext);
  // It came down by the compression of six contacts (about 2e-4 m each)...
  const double drop = x0.z() - s.bodies.x[p].z();
  CHECK(drop == Approx(6 * (fext + mp * g) / 1e5).epsilon(0.02));
  // ... never sideways, and it turned about its own axis at the given rate.
  CHECK(std::abs(s.bodies.x[p].x()) < 1e-15);
  CHECK(std::abs(s.bodies.x[p].y()) < 1e-15);
  CHECK(s.bodies.w[p].isApprox(Vec3(0, 0, spin)));
  const Quat expect(Eigen::AngleAxis<Scalar>(spin * s.time(), Vec3::UnitZ()));
  CHECK(std::abs(std::abs(s.bodies.q[p].dot(expect)) - 1) < 1e-9);
  CHECK(std::abs(s.bodies.v[p].z()) < 1e-4);
}

// A free piston along x under gravity along -z: only the axial part of its
// forces moves it (here the external force's x component), the off-axis
// velocity it was given is dropped at the first step, and the external force
// works through the potential so that the energy balance holds.
TEST_CASE("constrained piston: moves only along its own axis, at F.axis / m") {
  const double hx = 0.01, thick = 0.002, rhoP = 7800, dt = 1e-4;
  const double mp = 2 * hx * 2 * hx * thick * rhoP;
  const Vec3 fext(3.0, 1.0, -2.0);
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, -9.81]}]}\n"
    << "models:\n"
    << "  piston: {shape: plate, half_length_x: " << hx << ", half_length_y: " << hx
    << ", thickness: " << thick << ", density: " << rhoP
    << ", behavior: {law: constrained, external_force: [" << fext.x() << ", " << fext.y() << ", "
    << fext.z() << "]}}\n"
    << "objects:\n  - {model: piston, position: [0.1, 0.2, 0.3], velocity: [0.5, 0.7, 0.9], "
       "axis: [1, 0, 0]}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const double e0 = s.energies().total();
  const std::uint64_t n = 1000;
  s.advance(n);
  const double t = double(n) * dt, acc = fext.x() / mp;
  const Index k = s.indexOf(1);
  // Velocity Verlet is exact for a constant force; the first half kick
  // already dropped the off-axis 0.7 and 0.9 m/s.
  CHECK(s.bodies.x[k].x() == Approx(0.1 + 0.5 * t + 0.5 * acc * t * t).epsilon(1e-12));
  CHECK(s.bodies.v[k].x() == Approx(0.5 + acc * t).epsilon(1e-12));
  CHECK(s.bodies.x[k].y() == Approx(0.2).epsilon(1e-15));
  CHECK(s.bodies.x[k].z() == Approx(0.3).epsilon(1e-15));
  // (The axis [1, 0, 0] is the body's +z turned by a quaternion: exact to
  // round-off, so the velocity keeps a 1e-16-relative trace off the axis.)
  CHECK(std::abs(s.bodies.v[k].y()) < 1e-14 * std::abs(s.bodies.v[k].x()));
  CHECK(std::abs(s.bodies.v[k].z()) < 1e-14 * std::abs(s.bodies.v[k].x()));
  // Kinetic + potential (fields and external force) is conserved, apart from
  // the off-axis kinetic energy the constraint removed at the start.
  const double dropped = 0.5 * mp * (0.7 * 0.7 + 0.9 * 0.9);
  CHECK(s.energies().total() == Approx(e0 - dropped).epsilon(1e-9));
}

TEST_CASE("constrained: a bad parameter names the scenario line and what is allowed") {
  const std::string yaml = "vedo: 1\nplugins: [spheres, walls]\n"
                           "system: {dt: 1.0e-4, end_time: 1}\n"
                           "models:\n"
                           "  piston: {shape: sphere, radius: 0.01, density: 1000,\n"
                           "           behavior: {law: constrained, spinn: 3}}\n"
                           "objects:\n  - {model: piston, position: [0, 0, 0]}\n";
  try {
    test::harness().assemble(yaml);
    FAIL("accepted an unknown parameter");
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("test.yaml:6") != std::string::npos);
    CHECK(m.find("spinn") != std::string::npos);
    CHECK(m.find("spin") != std::string::npos);
  }
}
