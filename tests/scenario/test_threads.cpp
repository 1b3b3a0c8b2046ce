// Threads change only the order of sums: a run with 2 threads repeats itself
// bit for bit, and agrees with the 1-thread run to round-off. The bound
// stated here: positions within 1e-12 m (1e-9 of a radius) after 1 500 steps
// of a settling bed (settle-like, Hertz-Mindlin, 6 000 spheres), advanced in
// batches of 64 as vedo-sim does, so that the multi-threaded loop leaves and
// re-enters its parallel region at neighbour rebuilds (checked to happen).
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <omp.h>

using namespace vedo;

namespace {
const char* kBed = R"(vedo: 1
plugins: [spheres, walls, contact-laws]
system: {dt: 1.0e-5, end_time: 1.5e-2, skin: 2.0e-4, fields: [{type: gravity, g: [0, 0, -9.81]}]}
models:
  grain: {shape: sphere, radius: 1.0e-3, density: 2500, group: grains}
  wall: {shape: plane, behavior: fixed, group: walls}
objects:
  - lattice: {model: grain, type: hcp, origin: [1.05e-3, 1.05e-3, 1.02e-3], spacing: 2.02e-3, count: [20, 20, 15]}
  - {model: wall, position: [0, 0, 0], axis: [0, 0, 1]}
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}
  - {model: wall, position: [0.0425, 0, 0], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0.0380, 0], axis: [0, -1, 0]}
interactions:
  - between: [grains, grains]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [grains, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
)";

std::vector<Vec3> run(int threads) {
  omp_set_num_threads(threads);
  Assembly a = test::harness().assemble(kBed);
  Simulation& s = *a.simulation;
  for (int done = 0; done < 1500; done += 64) s.advance(std::min(64, 1500 - done));
  CHECK(s.rebuilds() >= 3);
  std::vector<Vec3> x(s.bodies.size());
  for (std::size_t i = 0; i < s.bodies.size(); ++i) x[s.bodies.id[i] - 1] = s.bodies.x[i];
  omp_set_num_threads(omp_get_num_procs());
  return x;
}
} // namespace

TEST_CASE("threads: repeatable bit for bit, and 1 vs 2 threads agree to round-off") {
  const auto one = run(1), twoA = run(2), twoB = run(2);
  REQUIRE(one.size() == 6005);
  double worst = 0;
  for (std::size_t k = 0; k < one.size(); ++k) {
    CHECK(twoA[k] == twoB[k]);
    worst = std::max(worst, (one[k] - twoA[k]).norm());
  }
  INFO("largest 1- vs 2-thread position difference " << worst << " m");
  CHECK(worst < 1e-12);
}
