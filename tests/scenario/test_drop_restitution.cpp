// A sphere dropped on a plate with the linear spring-dashpot law rebounds with
// the configured restitution, and each contact lasts pi / omega_d.
// Tolerances: e within 0.002 and contact time within 1 % (issue acceptance).
// Gravity acts during the contact too; the impact speeds are chosen so that
// its impulse over a contact (g t_c) stays below 5e-4 of the impact speed.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

TEST_CASE("sphere on a plate: restitution and contact time of the linear law") {
  const double r = 0.01, rho = 2500, m = 4.0 / 3.0 * M_PI * r * r * r * rho;
  const double omega = 1e5; // undamped contact frequency
  const double kn = m * omega * omega;
  for (double e : {0.3, 0.5, 0.8, 0.95}) {
    const double v0 = e < 0.4 ? 7.0 : e < 0.6 ? 2.5 : 1.0;
    const double zeta = -std::log(e) / std::sqrt(M_PI * M_PI + std::log(e) * std::log(e));
    const double tc = M_PI / (omega * std::sqrt(1 - zeta * zeta));
    const double dt = tc / 600;
    std::ostringstream y;
    y.precision(17);
    y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
      << "system: {dt: " << dt << ", end_time: 10, fields: [{type: gravity, g: [0, 0, -9.81]}]}\n"
      << "models:\n  ball: {shape: sphere, radius: " << r << ", density: " << rho << "}\n"
      << "  plate: {shape: plate, half_length_x: 1, half_length_y: 1, density: 0, behavior: "
         "fixed}\n"
      << "objects:\n  - {model: ball, position: [0, 0, " << r * 1.0001 << "], velocity: [0, 0, "
      << -v0 << "]}\n"
      << "  - {model: plate, position: [0, 0, 0]}\n"
      << "interactions:\n  - between: [ball, plate]\n    solver: spring-dashpot-friction\n"
      << "    params: {kn: " << kn << ", restitution: " << e << "}\n";
    Assembly a = test::harness().assemble(y.str());
    Simulation& s = *a.simulation;
    const Index b = s.indexOf(1);
    double prevGap = s.bodies.x[b].z() - r, prevT = 0;
    double vIn = 0, tIn = 0;
    std::vector<double> restitution, duration;
    bool inContact = false;
    while (restitution.size() < 3 && s.time() < 5) {
      const double vBefore = s.bodies.v[b].z();
      s.step();
      const double gap = s.bodies.x[b].z() - r;
      if (!inContact && gap < 0 && prevGap >= 0) {
        inContact = true;
        vIn = vBefore;
        tIn = prevT + (s.time() - prevT) * prevGap / (prevGap - gap); // crossing time
      } else if (inContact && gap >= 0 && prevGap < 0) {
        inContact = false;
        const double tOut = prevT + (s.time() - prevT) * (-prevGap) / (gap - prevGap);
        restitution.push_back(-s.bodies.v[b].z() / vIn);
        duration.push_back(tOut - tIn);
      }
      prevGap = gap;
      prevT = s.time();
    }
    REQUIRE(restitution.size() == 3);
    for (int k = 0; k < 3; ++k) {
      INFO("e = " << e << ", rebound " << k + 1);
      CHECK(std::abs(restitution[std::size_t(k)] - e) < 0.002);
      CHECK(duration[std::size_t(k)] == Approx(tc).epsilon(0.01));
    }
  }
}
