// The paper's section 5.3 findings on a reduced run: "zeta potential of 4 mV
// shows more compact packing" and "the more stabilized the suspension is, the
// slower they come to sediment".
//
// Reduced case (scenarios/colloids.yaml otherwise: same particles, medium,
// DLVO/JKR parameters, dt): 50 trimodal particles (10/30/10) at the same 40 %
// area density in a 3.2 um x 6.37 um box, 6000 g instead of 3000 g, 1 ms
// instead of 5 ms. The narrower box and the doubled field cut the settling
// distance by 4 and the time to cross it by 2 more; 6000 g keeps the load a
// sediment particle carries (~1e-11 N with a few particles above it) well
// below the 56 mV double-layer barrier (~8e-11 N at the 4 nm cut-off), so
// the repulsion still holds particles apart, as at 3000 g.
// Sedimentation progress is the particles' mean surface distance from the
// wall (what a snapshot shows). The link-based sediment fraction does not
// order the same way here (0.82 / 0.90 / 0.92 at 0.5 ms for 4 / 34 / 56 mV):
// a repulsive sediment is looser and thicker, so particles reach it sooner;
// docs/colloids.md discusses this.
#include "ColloidTestKit.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using namespace vedo;

namespace {

std::string reduced(double zeta) {
  std::ostringstream y;
  y << R"(vedo: 1
plugins: [spheres, walls, contact-laws, colloids]
system:
  dt: 1.5e-9
  end_time: 1.0e-3
  output: {file: reduced.h5, every: 1.0e-4}
  fields:
    - {type: acceleration, a: [-58860, 0, 0]}
    - {type: gravity, g: [0, -9.81, 0]}
  skin: 3.0e-8
  seed: 1
  max_overlap_ratio: 0.3
models:
  large:  {shape: sphere, radius: 0.275e-6, density: 3970, group: particles, behavior: &medium {law: langevin, viscosity: 8.9e-4, temperature: 298.15, fluid_density: 997, plane: xy}}
  medium: {shape: sphere, radius: 0.225e-6, density: 3970, group: particles, behavior: *medium}
  small:  {shape: sphere, radius: 0.175e-6, density: 3970, group: particles, behavior: *medium}
  wall:   {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - random_fill:
      models: [{model: large, count: 10}, {model: medium, count: 30}, {model: small, count: 10}]
      box: {lo: [0, 0, 0], hi: [3.2e-6, 6.37e-6, 0]}
      seed: 3
      min_gap: 1.0e-8
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - {model: wall, position: [3.2e-6, 0, 0], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}
  - {model: wall, position: [0, 6.37e-6, 0], axis: [0, -1, 0]}
interactions:
  - between: [particles, particles]
    solver: dlvo-jkr
    params: {hamaker: 3.67e-20, zeta_potential: )"
    << zeta << R"(, ionic_strength: 1.0e-3, temperature: 298.15,
             relative_permittivity: 78.5, youngs_modulus: 3.8e8, poisson_ratio: 0.22,
             work_of_adhesion: 0.036, cutoff_gap: 4.0e-9, range: 6.0e-8, damping: 0.3}
  - between: [particles, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 3.8e8, poisson_ratio: 0.22, restitution: 0.3, friction: 0}
measurements:
  sediment: {type: colloid-sediment, group: particles}
  clusters: {type: colloid-clusters, group: particles}
)";
  return y.str();
}

struct Series {
  std::vector<double> time, fraction, packing, distance;
  double coordination = 0;
};

Series run(double zeta) {
  Assembly a = coltest::kernel().assemble(reduced(zeta));
  Simulation& s = *a.simulation;
  REQUIRE(a.measurements.size() == 2);
  Measurement& sed = *a.measurements[0].measurement;
  Measurement& clu = *a.measurements[1].measurement;
  Series out;
  double v[4];
  const std::uint64_t every = s.outputInterval();
  while (true) {
    sed.sample(s, v);
    out.time.push_back(s.time());
    out.fraction.push_back(v[0]);
    out.packing.push_back(v[1]);
    out.distance.push_back(v[3]);
    if (s.stepIndex() >= s.totalSteps()) break;
    s.advance(every);
  }
  clu.sample(s, v);
  out.coordination = v[0];
  return out;
}

} // namespace

TEST_CASE("paper 5.3, reduced: the lower the zeta potential, the faster the particles settle "
          "and the denser the sediment (4, 34, 56 mV)",
          "[paper]") {
  const Series z4 = run(0.004), z34 = run(0.034), z56 = run(0.056);
  REQUIRE(z4.time.size() == 11);
  std::ostringstream table;
  for (std::size_t k = 0; k < z4.time.size(); ++k)
    table << z4.time[k] * 1e3 << " ms: mean distance [um] " << z4.distance[k] * 1e6 << " / "
          << z34.distance[k] * 1e6 << " / " << z56.distance[k] * 1e6 << ", sediment fraction "
          << z4.fraction[k] << " / " << z34.fraction[k] << " / " << z56.fraction[k] << ", packing "
          << z4.packing[k] << " / " << z34.packing[k] << " / " << z56.packing[k] << "\n";
  INFO("4 / 34 / 56 mV\n"
       << table.str() << "coordination " << z4.coordination << " / " << z34.coordination << " / "
       << z56.coordination);
  // Settling: the particles' mean distance from the wall, at 0.5 ms (half
  // way, measured differences 28 and 20 nm) and at the end (32 and 36 nm);
  // margin 10 nm.
  const double margin = 10e-9;
  for (std::size_t k : {std::size_t(5), std::size_t(10)}) {
    CHECK(z4.distance[k] + margin < z34.distance[k]);
    CHECK(z34.distance[k] + margin < z56.distance[k]);
  }
  // Packing at 1 ms: measured 0.735 / 0.703 / 0.683; margins 0.01.
  CHECK(z4.packing.back() > z34.packing.back() + 0.01);
  CHECK(z34.packing.back() > z56.packing.back() + 0.01);
  // The sediment is complete in all three by 1 ms: the comparison is of
  // finished sediments, not of one still forming.
  CHECK(z4.fraction.back() >= 0.95);
  CHECK(z56.fraction.back() >= 0.95);
  // Attraction bonds particles (measured coordination 3.5), repulsion keeps
  // them apart (0 at 56 mV).
  CHECK(z4.coordination > 2.5);
  CHECK(z56.coordination < 0.5);
}
