// The paper's section 5.3 claims, as docs/colloids.md reads them, on a
// reduced run with several seeds:
//   1. chains, not compact clusters, where the suspension is stabilised
//      (56, 52, 34 mV): "chain formation is observed";
//   2. at 4 mV "agglomeration occurs before they reach the sediment", into
//      compact aggregates ("more compact packing");
//   3. "the more stabilized the suspension is, the slower they come to
//      sediment": t50 (half the particles in the sediment) orders
//      56 > 34 > 4 mV.
// The full runs (scenarios/colloids*.yaml, 400 particles, 5 ms, three seeds
// each) check the same claims at full size; docs/colloids.md has both.
//
// Reduced case (otherwise as scenarios/colloids.yaml: particles, medium,
// DLVO/JKR at 0.1 mM, dt): 50 trimodal particles (10/30/10) at the same 40 %
// area density in a strip 6.37 um along the centrifugal field and 3.2 um
// across, 6000 g instead of 3000 g, 1.5 ms instead of 5 ms. Half the column
// under twice the field puts the same load on the bottom of the sediment as
// the full run (what pushes stabilised particles through the barrier into
// the contacts that make chains), and the particles cross half the distance
// twice as fast: 1/4 of the time.
#include "ColloidTestKit.hpp"
#include "Structure.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using namespace vedo;

namespace {

std::string reduced(double zeta, int fillSeed, int systemSeed) {
  std::ostringstream y;
  y << R"(vedo: 1
plugins: [spheres, walls, contact-laws, colloids]
system:
  dt: 1.5e-9
  end_time: 1.5e-3
  output: {file: reduced.h5, every: 1.0e-5}
  fields:
    - {type: acceleration, a: [-58860, 0, 0]}
    - {type: gravity, g: [0, -9.81, 0]}
  skin: 3.0e-8
  seed: )"
    << systemSeed << R"(
  max_overlap_ratio: 0.3
models:
  large:  {shape: sphere, radius: 0.275e-6, density: 3970, group: particles, behavior: &medium {law: langevin, viscosity: 8.9e-4, temperature: 298.15, fluid_density: 997, plane: xy}}
  medium: {shape: sphere, radius: 0.225e-6, density: 3970, group: particles, behavior: *medium}
  small:  {shape: sphere, radius: 0.175e-6, density: 3970, group: particles, behavior: *medium}
  wall:   {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - random_fill:
      models: [{model: large, count: 10}, {model: medium, count: 30}, {model: small, count: 10}]
      box: {lo: [0, 0, 0], hi: [6.37e-6, 3.2e-6, 0]}
      seed: )"
    << fillSeed << R"(
      min_gap: 1.0e-8
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - {model: wall, position: [6.37e-6, 0, 0], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}
  - {model: wall, position: [0, 3.2e-6, 0], axis: [0, -1, 0]}
interactions:
  - between: [particles, particles]
    solver: dlvo-jkr
    params: {hamaker: 3.67e-20, zeta_potential: )"
    << zeta << R"(, ionic_strength: 1.0e-4, temperature: 298.15,
             relative_permittivity: 78.5, youngs_modulus: 3.8e8, poisson_ratio: 0.22,
             work_of_adhesion: 0.036, cutoff_gap: 4.0e-9, range: 1.82e-7, damping: 0.3}
  - between: [particles, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 3.8e8, poisson_ratio: 0.22, restitution: 0.3, friction: 0}
measurements:
  sediment: {type: colloid-sediment, group: particles, direction: [-1, 0, 0], link_gap: 6.0e-8}
  clusters: {type: colloid-clusters, group: particles}
)";
  return y.str();
}

struct Outcome {
  double t50 = 0, coordination = 0, chainFraction = 0, largest = 0;
  double arrivedAggregated = 0; // of the particles that joined the sediment during the run
  int arrivals = 0;
};

// The run, and for every particle that joins the sediment at some output
// whether it was in a contact cluster of 2 or more at the output before.
Outcome run(double zeta, int fillSeed, int systemSeed) {
  Assembly a = coltest::kernel().assemble(reduced(zeta, fillSeed, systemSeed));
  Simulation& s = *a.simulation;
  REQUIRE(a.measurements.size() == 2);
  Measurement& sed = *a.measurements[0].measurement;
  Measurement& clu = *a.measurements[1].measurement;
  std::vector<Vec3> x;
  std::vector<Scalar> r;
  auto gather = [&] {
    x.clear();
    r.clear();
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
      if (std::isfinite(s.bodies.radius[i])) {
        x.push_back(s.bodies.x[i]);
        r.push_back(s.bodies.radius[i]);
      }
  };
  gather();
  std::vector<std::uint8_t> wasIn =
      colloids::structure::sediment(x, r, Vec3::Zero(), Vec3(-1, 0, 0), 6e-8);
  std::vector<std::uint32_t> clusterSize(x.size());
  Outcome out;
  int aggregated = 0;
  double v[5];
  const std::uint64_t every = s.outputInterval();
  while (true) {
    // Cluster sizes now, for the particles that join at the next output.
    const auto root =
        colloids::structure::components(x.size(), colloids::structure::neighbourPairs(x, r, 4e-9));
    std::fill(clusterSize.begin(), clusterSize.end(), 0u);
    for (auto k : root) ++clusterSize[k];
    sed.sample(s, v);
    if (s.stepIndex() >= s.totalSteps()) break;
    s.advance(every);
    gather();
    const auto in = colloids::structure::sediment(x, r, Vec3::Zero(), Vec3(-1, 0, 0), 6e-8);
    for (std::size_t k = 0; k < x.size(); ++k)
      if (in[k] && !wasIn[k]) {
        ++out.arrivals;
        aggregated += clusterSize[root[k]] >= 2;
      }
    wasIn = in;
  }
  for (const auto& sv : sed.summary())
    if (sv.name == "t50") out.t50 = sv.value;
  clu.sample(s, v);
  out.coordination = v[0];
  out.largest = v[1];
  out.chainFraction = v[3];
  out.arrivedAggregated = out.arrivals ? double(aggregated) / out.arrivals : 0;
  return out;
}

std::string describe(const char* zeta, const Outcome& o) {
  std::ostringstream s;
  s << zeta << ": t50 " << o.t50 * 1e3 << " ms, coordination " << o.coordination
    << ", largest cluster " << o.largest << ", chain fraction " << o.chainFraction << ", "
    << o.arrivals << " arrivals, " << o.arrivedAggregated << " of them in aggregates\n";
  return s.str();
}

void checkClaims(int fillSeed, int systemSeed) {
  const Outcome z56 = run(0.056, fillSeed, systemSeed), z34 = run(0.034, fillSeed, systemSeed),
                z4 = run(0.004, fillSeed, systemSeed);
  INFO("seeds " << fillSeed << "/" << systemSeed << "\n"
                << describe("56 mV", z56) << describe("34 mV", z34) << describe("4 mV", z4));
  // 3. Slower the more stabilised: t50 (resolved to the 10 us output
  //    interval) orders 56 > 34 > 4 mV.
  CHECK(z56.t50 > z34.t50);
  CHECK(z34.t50 > z4.t50);
  // 2. At 4 mV most particles arrive as part of an aggregate (an attractive
  //    contact formed in the suspension), stabilised ones one by one; the
  //    4 mV aggregates are compact: mean coordination of 3 or more (a chain
  //    has 2, a close-packed 2D aggregate up to 6).
  CHECK(z4.arrivedAggregated >= 0.5);
  CHECK(z34.arrivedAggregated <= 0.1);
  CHECK(z56.arrivedAggregated <= 0.1);
  CHECK(z4.coordination >= 3);
  // 1. Chains where stabilised: the contacts the sediment's load forces
  //    through the barrier leave a mean coordination below 3, fewer the
  //    higher the barrier, and at 56 mV at least half the particles of the
  //    clusters are chain links (2 contacts or fewer).
  CHECK(z34.coordination < 3);
  CHECK(z56.coordination < z34.coordination);
  CHECK(z56.chainFraction >= 0.5);
}

} // namespace

TEST_CASE("paper 5.3, reduced, seeds 3/1: chains when stabilised, compact aggregates formed "
          "before the sediment at 4 mV, slower sedimentation the more stabilised",
          "[paper]") {
  checkClaims(3, 1);
}

TEST_CASE("paper 5.3, reduced, seeds 4/2: chains when stabilised, compact aggregates formed "
          "before the sediment at 4 mV, slower sedimentation the more stabilised",
          "[paper]") {
  checkClaims(4, 2);
}

TEST_CASE("paper 5.3, reduced, seeds 5/3: chains when stabilised, compact aggregates formed "
          "before the sediment at 4 mV, slower sedimentation the more stabilised",
          "[paper]") {
  checkClaims(5, 3);
}
