// The `prescribed` law: a shaker follows x0 + v t + A (sin(2 pi f t + phase) -
// sin(phase)) and spins at a constant rate, whatever hits it. Checked against
// the closed form at several times, through both stepping paths (step() and
// the fused advance()).
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("prescribed shaker: position, velocity and orientation follow the closed form") {
  const Vec3 x0(0.01, -0.02, 0.05), v(0.1, 0, -0.05), amp(0.002, 0.001, 0.003), w(0, 0, 4.0);
  const double f = 25, phase = 0.7, dt = 1e-5, om = 2 * M_PI * f;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, -9.81]}]}\n"
    << "models:\n"
    << "  shaker: {shape: plate, half_length_x: 0.05, half_length_y: 0.05, thickness: 0.005, "
       "density: 7800, behavior: {law: prescribed, velocity: [0.1, 0, -0.05], amplitude: [0.002, "
       "0.001, 0.003], frequency: 25, phase: 0.7, angular_velocity: [0, 0, 4]}}\n"
    << "  grain: {shape: sphere, radius: 0.004, density: 2500}\n"
    << "objects:\n  - {model: shaker, position: [" << x0.x() << ", " << x0.y() << ", " << x0.z()
    << "]}\n"
    // Grains resting on it push on it; the shaker must not care.
    << "  - {model: grain, position: [0.01, -0.02, 0.0575]}\n"
    << "  - {model: grain, position: [0.02, -0.01, 0.0575]}\n"
    << "interactions:\n  - between: [grain, shaker]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.5}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const Energies e0 = s.energies();
  int checked = 0;
  for (std::uint64_t target : {1ull, 7ull, 1000ull, 1733ull, 4000ull, 10001ull}) {
    const std::uint64_t n = target - s.stepIndex();
    if (n % 2)
      for (std::uint64_t k = 0; k < n; ++k) s.step();
    else
      s.advance(n);
    const double t = double(target) * dt;
    const Index k = s.indexOf(1);
    const Vec3 x = x0 + v * t + amp * (std::sin(om * t + phase) - std::sin(phase));
    const Vec3 u = v + amp * om * std::cos(om * t + phase);
    INFO("t = " << t << ": x " << s.bodies.x[k].transpose() << ", expected " << x.transpose());
    CHECK((s.bodies.x[k] - x).norm() < 1e-14);
    CHECK((s.bodies.v[k] - u).norm() < 1e-11);
    CHECK((s.bodies.w[k] - w).norm() == 0.0);
    const Quat q(Eigen::AngleAxis<Scalar>(w.z() * t, Vec3::UnitZ()));
    CHECK(std::abs(std::abs(s.bodies.q[k].dot(q)) - 1) < 1e-12);
    ++checked;
  }
  CHECK(checked == 6);
  // The grains did touch it (so its motion was checked under load).
  const Energies e = s.energies();
  CHECK(e.dissipated > 0);
  // What the shaker put into the grains is booked as exchanged, so the
  // balance closes to the integration error (1 % of the work put in).
  const double balance =
      (e.total() + e.dissipated - e.exchanged) - (e0.total() + e0.dissipated - e0.exchanged);
  INFO("exchanged " << e.exchanged - e0.exchanged << " J, dissipated " << e.dissipated
                    << " J, balance error " << balance << " J");
  CHECK(e.exchanged - e0.exchanged > 0);
  CHECK(std::abs(balance) < 1e-2 * (e.exchanged - e0.exchanged));
}

TEST_CASE("prescribed with start: at rest until start, then the closed form in t - start") {
  // A gate: still while a fill settles, then sliding away and turning.
  const Vec3 x0(0, 0, -0.01), v(0.5, 0, 0), w(0, 0, 2.0);
  const double start = 0.0123, dt = 1e-5;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, -9.81]}]}\n"
    << "models:\n"
    << "  gate: {shape: plate, half_length_x: 0.05, half_length_y: 0.05, thickness: 0.005, "
       "density: 7800, behavior: {law: prescribed, velocity: [0.5, 0, 0], angular_velocity: [0, "
       "0, 2], start: "
    << start << "}}\n"
    << "  grain: {shape: sphere, radius: 0.004, density: 2500}\n"
    << "objects:\n  - {model: gate, position: [0, 0, -0.01]}\n"
    << "  - {model: grain, position: [0.01, 0, -0.0035]}\n"
    << "interactions:\n  - between: [grain, gate]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.5}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const Index k = s.indexOf(1);
  for (std::uint64_t target : {1ull, 600ull, 1230ull, 1231ull, 1500ull, 4001ull}) {
    s.advance(target - s.stepIndex());
    const double t = double(target) * dt, since = std::max(0.0, t - start);
    INFO("t = " << t << ": x " << s.bodies.x[k].transpose());
    CHECK((s.bodies.x[k] - (x0 + v * since)).norm() < 1e-14);
    CHECK((s.bodies.v[k] - (t > start ? v : Vec3::Zero())).norm() == 0.0);
    const Quat q(Eigen::AngleAxis<Scalar>(w.z() * since, Vec3::UnitZ()));
    CHECK(std::abs(std::abs(s.bodies.q[k].dot(q)) - 1) < 1e-12);
  }
}
