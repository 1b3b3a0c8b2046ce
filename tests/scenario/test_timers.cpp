// Per-phase timers: detection and impact solving are measured inside the
// contact phase, and the phases add up to no more than the wall time.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <sstream>

using namespace vedo;

TEST_CASE("timers: detection and solving are parts of the contact phase") {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, contact-laws]\n"
    << "system: {dt: 1.0e-6, end_time: 1.0e-3, periodic: {axes: [x, y, z], lo: [0, 0, 0], hi: "
       "[0.0399, 0.0399, 0.0399]}}\n"
    << "models:\n  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads}\n"
    << "objects:\n  - lattice: {model: bead, type: sc, origin: [0.001, 0.001, 0.001], spacing: "
       "0.001995, count: [20, 20, 20]}\n"
    << "interactions:\n  - between: [beads, beads]\n    solver: hertz-mindlin\n"
    << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.45, restitution: 0.5, friction: "
       "0.5}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const StepTimers before = s.timers(); // assembly's rebuild and impacts are in it
  const auto t0 = std::chrono::steady_clock::now();
  s.advance(200);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const StepTimers& tm = s.timers();
  CHECK(s.contactCount() == 6 * 8000 / 2); // 6 neighbours each (periodic), each pair once
  CHECK(tm.detect > 0);
  CHECK(tm.solve > 0);
  CHECK(tm.detect + tm.solve <= tm.detectSolve * 1.001);
  const double spent = (tm.detectSolve - before.detectSolve) + (tm.motion - before.motion) +
                       (tm.neighbours - before.neighbours);
  CHECK(spent <= wall * 1.01 + 1e-4);
}
