// A model's constant external force and its mass scaling (density_factor):
// both are resolved at assembly into one acceleration per model, so they are
// checked here against closed forms of the motion they must produce.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {

std::string freeSphere(double dt, const Vec3& g, const Vec3& force, double factor) {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres]\n"
    << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [" << g.x() << ", "
    << g.y() << ", " << g.z() << "]}]}\n"
    << "models:\n  ball: {shape: sphere, radius: 0.01, density: 2000, density_factor: " << factor
    << ", behavior: {law: mobile, external_force: [" << force.x() << ", " << force.y() << ", "
    << force.z() << "]}}\n"
    << "objects:\n  - {model: ball, position: [0.1, 0.2, 0.3], velocity: [1, 0, 0]}\n";
  return y.str();
}

const double kMass = 4.0 / 3.0 * M_PI * 1e-6 * 2000; // the ball's real mass, kg

} // namespace

// Velocity Verlet is exact under a constant force: x = x0 + v0 t + a t^2 / 2.
TEST_CASE("external force: a free sphere accelerates at F / m (plus the fields)") {
  const Vec3 force(0.01, -0.02, 0.03), g(0, 0, -9.81);
  struct Case {
    Vec3 g;
    double factor;
  };
  for (const Case& c : {Case{Vec3::Zero(), 1.0}, Case{g, 1.0}, Case{Vec3::Zero(), 5.0}}) {
    const double dt = 1e-4;
    Assembly a = test::harness().assemble(freeSphere(dt, c.g, force, c.factor));
    Simulation& s = *a.simulation;
    s.advance(500);
    const double t = 500 * dt;
    // The inertia is factor x m; the external force is a force, so it
    // accelerates the scaled inertia.
    const Vec3 acc = c.g / c.factor + force / (c.factor * kMass);
    const Vec3 x = Vec3(0.1, 0.2, 0.3) + Vec3(1, 0, 0) * t + 0.5 * acc * t * t;
    const Vec3 v = Vec3(1, 0, 0) + acc * t;
    const Index k = s.indexOf(1);
    INFO("g = " << c.g.z() << ", density_factor " << c.factor << ": x " << s.bodies.x[k].transpose()
                << ", expected " << x.transpose());
    CHECK((s.bodies.x[k] - x).norm() < 1e-12);
    CHECK((s.bodies.v[k] - v).norm() < 1e-12);
  }
}

// With density_factor s the body's inertia is s m while gravity still pulls
// its real mass m: it falls at g / s, and a contact of stiffness k lasts
// pi sqrt(s m / k), sqrt(s) times the unscaled one. The ball hits at 1 m/s, so
// that gravity's offset of the contact oscillation (m g / k against an
// amplitude v / omega) stays below 1e-4 of it and the half period is exact.
TEST_CASE("mass scaling: falls at g / factor, contacts last sqrt(factor) longer") {
  const double r = 0.01, g = 9.81, kn = 1e6, dt = 2e-6, v0 = -1, z0 = r + 1e-4;
  double durationUnscaled = 0;
  for (double factor : {1.0, 4.0, 100.0}) {
    std::ostringstream y;
    y.precision(17);
    y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
      << "system: {dt: " << dt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g
      << "]}]}\n"
      << "models:\n  ball: {shape: sphere, radius: " << r
      << ", density: 2000, density_factor: " << factor << "}\n"
      << "  floor: {shape: plane, behavior: fixed}\n"
      << "objects:\n  - {model: ball, position: [0, 0, " << z0 << "], velocity: [0, 0, " << v0
      << "]}\n"
      << "  - {model: floor, position: [0, 0, 0]}\n"
      << "interactions:\n  - between: [ball, floor]\n    solver: spring-dashpot-friction\n"
      << "    params: {kn: " << kn << ", restitution: 1.0}\n";
    Assembly a = test::harness().assemble(y.str());
    Simulation& s = *a.simulation;
    const Index b = s.indexOf(1);
    const double e0 = s.energies().total();
    // Free fall: z = z0 + v0 t - (g / s) t^2 / 2, exactly.
    s.advance(20);
    const double t = 20 * dt;
    CHECK(s.bodies.x[b].z() == Approx(z0 + v0 * t - 0.5 * (g / factor) * t * t).epsilon(1e-13));
    // The first contact: from touching to leaving (linear interpolation of
    // the crossings, as in the restitution test).
    double prevGap = s.bodies.x[b].z() - r, prevT = s.time(), tIn = -1, tOut = -1;
    double worstDrift = 0;
    while (tOut < 0 && s.time() < 1) {
      s.step();
      const double gap = s.bodies.x[b].z() - r;
      if (tIn < 0 && gap < 0 && prevGap >= 0)
        tIn = prevT + (s.time() - prevT) * prevGap / (prevGap - gap);
      if (tIn >= 0 && gap >= 0 && prevGap < 0)
        tOut = prevT + (s.time() - prevT) * (-prevGap) / (gap - prevGap);
      worstDrift = std::max(worstDrift, std::abs(s.energies().total() - e0));
      prevGap = gap;
      prevT = s.time();
    }
    REQUIRE(tOut > 0);
    const double duration = tOut - tIn;
    const double expected = M_PI * std::sqrt(factor * kMass / kn);
    INFO("density_factor " << factor << ": contact " << duration << " s, expected " << expected);
    CHECK(duration == Approx(expected).epsilon(0.01));
    if (factor == 1.0) durationUnscaled = duration;
    CHECK(duration / durationUnscaled == Approx(std::sqrt(factor)).epsilon(1e-3));
    // The energy balance holds with the scaled kinetic energy and the real
    // weight's potential (undamped contact: only the integrator's error).
    CHECK(worstDrift < 1e-3 * 0.5 * factor * kMass * v0 * v0);
  }
}

TEST_CASE("mass scaling: a sphere at rest on the floor weighs its real mass") {
  std::ostringstream y;
  y.precision(17);
  const double r = 0.01, g = 9.81, kn = 1e4;
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: 1.0e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, " << -g << "]}]}\n"
    << "models:\n  ball: {shape: sphere, radius: " << r << ", density: 2000, density_factor: 50}\n"
    << "  floor: {shape: plane, behavior: fixed}\n"
    << "objects:\n  - {model: ball, position: [0, 0, " << r << "]}\n"
    << "  - {model: floor, position: [0, 0, 0]}\n"
    << "interactions:\n  - between: [ball, floor]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kn << ", restitution: 0.2}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  s.advance(100000); // 1 s: many decay times of the (slowed) contact oscillation
  const Index b = s.indexOf(1);
  CHECK(s.bodies.f[b].z() == Approx(kMass * g).epsilon(1e-6));
  CHECK(r - s.bodies.x[b].z() == Approx(kMass * g / kn).epsilon(1e-6));
  CHECK(s.bodies.mass[b] == Approx(50 * kMass).epsilon(1e-15)); // the inertia is scaled
}

TEST_CASE("mass scaling: a non-positive density_factor names its line") {
  const std::string yaml = "vedo: 1\nplugins: [spheres]\n"
                           "system: {dt: 1.0e-4, end_time: 1}\n"
                           "models:\n"
                           "  ball: {shape: sphere, radius: 0.01, density: 1000,\n"
                           "         density_factor: 0}\n"
                           "objects:\n  - {model: ball, position: [0, 0, 0]}\n";
  try {
    test::harness().assemble(yaml);
    FAIL("accepted density_factor 0");
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("test.yaml:6") != std::string::npos);
    CHECK(m.find("> 0") != std::string::npos);
  }
}
