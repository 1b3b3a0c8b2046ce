// Insertion: bodies that enter during the run follow the requested rate
// within one body, never overlap what is there, keep the requested size
// distribution, and say so when they cannot be placed.
#include "Harness.hpp"
#include "vedo/Error.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {

// A 4 x 4 cm box of planes, beads of 1 mm radius (or a distribution) poured
// from a region near its top; `insert` is the rule's body.
std::string scene(const std::string& insert, const std::string& extra = "",
                  const std::string& gravity = "[0, 0, -9.81]") {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system:\n  dt: 2.0e-5\n  end_time: 0.2\n  fields: [{type: gravity, g: " << gravity << "}]\n"
    << "models:\n  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads}\n"
    << "  wall: {shape: plane, behavior: fixed, group: walls}\n"
    << "objects:\n"
    << "  - {model: wall, position: [0, 0, 0]}\n"
    << "  - {model: wall, position: [-0.02, 0, 0], axis: [1, 0, 0]}\n"
    << "  - {model: wall, position: [0.02, 0, 0], axis: [-1, 0, 0]}\n"
    << "  - {model: wall, position: [0, -0.02, 0], axis: [0, 1, 0]}\n"
    << "  - {model: wall, position: [0, 0.02, 0], axis: [0, -1, 0]}\n"
    << extra << "insert:\n  - " << insert << "\n"
    << "interactions:\n"
    << "  - between: [beads, beads]\n    solver: hertz-mindlin\n"
    << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}\n"
    << "  - between: [beads, walls]\n    solver: hertz-mindlin\n"
    << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}\n";
  return y.str();
}

// The largest overlap (sum of radii - distance, or radius - surface
// distance for the walls) of the bodies with ids in [lo, hi) with any other
// (the store is re-sorted at rebuilds: bodies are found by id).
double worstOverlap(const Simulation& s, BodyId lo, BodyId hi) {
  const BodyStore& b = s.bodies;
  double worst = -1;
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (b.id[i] < lo || b.id[i] >= hi) break;
      if (j == i) continue;
      if (std::isfinite(b.radius[j])) {
        worst = std::max(worst, b.radius[i] + b.radius[j] - (b.x[i] - b.x[j]).norm());
      } else {
        const ShapeKind& k = s.shapes[b.shape[j]];
        worst = std::max(worst, b.radius[i] - k.type->surfaceDistance(
                                                  b, Index(j), k.table.row(b.shapeRow[j]), b.x[i]));
      }
    }
  return worst;
}

} // namespace

TEST_CASE("insertion: a rate in bodies/s is followed within one body, with no overlap") {
  // every: one body per insertion step, the finest the rate allows.
  Assembly a = test::harness().assemble(
      scene("{model: bead, box: {lo: [-0.015, -0.015, 0.03], hi: [0.015, 0.015, 0.05]}, rate: "
            "4000, start: 0.01, end: 0.11, every: 2.5e-4, velocity: [0, 0, -0.5], seed: 4}"));
  Simulation& s = *a.simulation;
  REQUIRE(s.insertions.size() == 1);
  const InsertionState& r = s.insertions[0];
  CHECK(r.count() == 400); // 4000 /s over 0.1 s
  CHECK(s.bodies.size() == 5);
  double worst = -1;
  std::size_t checks = 0;
  while (s.stepIndex() < 6000) {
    const std::uint64_t before = r.inserted;
    s.advance(1);
    const double elapsed = s.time() - 0.01;
    const double n = double(r.inserted);
    INFO("t = " << s.time() << " s, inserted " << n);
    // Never ahead of the rate; at every insertion step within one body of it.
    REQUIRE(n <= std::max(0.0, 4000 * elapsed) + 1e-9);
    const std::uint64_t st = s.stepIndex();
    if (st >= r.firstStep && st <= r.lastStep && (st - r.firstStep) % r.everySteps == 0)
      REQUIRE(n > 4000 * elapsed - 1 - 1e-9);
    if (r.inserted > before) {
      worst = std::max(worst, worstOverlap(s, r.firstId + before, r.firstId + r.inserted));
      ++checks;
    }
  }
  CHECK(r.inserted == 400);
  CHECK(r.failedSteps == 0);
  CHECK(checks > 100);
  INFO("largest overlap of an inserted body at its insertion: " << worst << " m");
  CHECK(worst <= 0); // placed clear of everything (tolerance 0)
}

TEST_CASE("insertion: by default a stream enters in batches, each clear of the one before") {
  // Through a face at 0.5 m/s: a batch waits until the one before has moved
  // a diameter (2 mm / 0.5 m/s = 4 ms) and fills at most half of what random
  // placement can (0.5 x 0.547 of the 3 x 3 cm face over pi r^2 = 78 beads);
  // so 5000 beads/s go in 20 beads every 4 ms: an insertion step (and its
  // neighbour rebuild) a batch, not a body.
  Assembly a = test::harness().assemble(
      scene("{model: bead, face: {centre: [0, 0, 0.05], normal: [0, 0, -1], half_length_x: 0.015, "
            "half_length_y: 0.015}, rate: 5000, start: 0, end: 0.1, velocity: [0, 0, -0.5], "
            "seed: 5}"));
  Simulation& s = *a.simulation;
  REQUIRE(s.insertions.size() == 1);
  const InsertionState& r = s.insertions[0];
  CHECK(r.count() == 500);
  CHECK(r.everySteps == 200); // 4 ms of 2e-5 s
  std::size_t batches = 0;
  double worst = -1;
  while (s.stepIndex() < 6000) {
    const std::uint64_t before = r.inserted;
    s.advance(1);
    const double n = double(r.inserted), elapsed = s.time();
    INFO("t = " << elapsed << " s, inserted " << n);
    const double due = std::min(500.0, 5000 * elapsed);
    REQUIRE(n <= due + 1e-9);         // never ahead of the rate
    REQUIRE(n > due - 20 - 1 - 1e-9); // behind by at most a batch
    if (r.inserted > before) {
      worst = std::max(worst, worstOverlap(s, r.firstId + before, r.firstId + r.inserted));
      ++batches;
    }
  }
  CHECK(r.inserted == 500);
  CHECK(r.failedSteps == 0);
  CHECK(batches == 25); // at 4, 8, ..., 96 ms and the last step (100 ms); none due at 0
  CHECK(worst <= 0);
}

TEST_CASE("insertion: kg/s with a log-normal distribution; the inserted sizes pass KS at 1 %") {
  // 0.1 kg/s of beads d ~ log-normal(median 1.5 mm, sigma 0.25) by number,
  // truncated to [0.8, 3] mm, through a face 1 cm below the top.
  const double median = 1.5e-3, sigma = 0.25, lo = 0.8e-3, hi = 3e-3;
  Assembly a = test::harness().assemble(scene(
      "{model: bead, face: {centre: [0, 0, 0.05], normal: [0, 0, -1], half_length_x: 0.018, "
      "half_length_y: 0.018}, mass_rate: 0.1, start: 0, end: 0.1, velocity: [0, 0, -1], "
      "distribution: {type: log-normal, median: 1.5e-3, sigma: 0.25, min: 0.8e-3, max: 3e-3}, "
      "seed: 11}"));
  Simulation& s = *a.simulation;
  const InsertionState& r = s.insertions.at(0);
  double mmax = 0;
  for (std::size_t k = 1; k < r.cumMass.size(); ++k)
    mmax = std::max(mmax, r.cumMass[k] - r.cumMass[k - 1]);
  // Drawn: the longest run of bodies within 0.01 kg.
  CHECK(r.cumMass.back() <= 0.01 * (1 + 1e-12));
  CHECK(r.cumMass.back() > 0.01 - mmax);
  // Behind the rate by at most one batch (what the rate brings between two
  // insertion steps) and two bodies.
  const double batch = 0.1 * double(r.everySteps) * 2e-5;
  while (s.stepIndex() < 5000) {
    s.advance(1);
    const double target = 0.1 * s.time();
    INFO("t = " << s.time());
    REQUIRE(r.insertedMass() <= target * (1 + 1e-12));
    REQUIRE(r.insertedMass() > std::min(target, r.cumMass.back()) - batch - 2 * mmax);
  }
  REQUIRE(r.inserted == r.count());
  const SizeStatistics st = s.insertedStatistics(0);
  CHECK(st.mass == Approx(r.cumMass.back()).epsilon(1e-12));
  CHECK(st.minDiameter >= lo);
  CHECK(st.maxDiameter <= hi);
  // KS against the truncated log-normal, on what actually entered.
  std::vector<double> d;
  for (std::uint64_t k = 0; k < r.inserted; ++k) d.push_back(2 * s.pendingBodies.radius[r.rows[k]]);
  std::sort(d.begin(), d.end());
  const auto F = [&](double x) {
    return 0.5 * std::erfc(-std::log(x / median) / sigma / std::sqrt(2.0));
  };
  double ks = 0;
  const double n = double(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double f = (F(d[k]) - F(lo)) / (F(hi) - F(lo));
    ks = std::max({ks, std::abs(double(k + 1) / n - f), std::abs(double(k) / n - f)});
  }
  INFO(d.size() << " bodies, KS distance " << ks << ", critical " << 1.628 / std::sqrt(n));
  CHECK(d.size() > 1000);
  CHECK(ks < 1.628 / std::sqrt(n));
}

TEST_CASE("insertion: a region that fills up says how many could not be placed") {
  // No gravity and no velocity: the bodies stay where they are put, and a
  // 1 cm box holds far fewer than the 2000 asked for over 0.01 s.
  Assembly a = test::harness().assemble(
      scene("{model: bead, box: {lo: [0, 0, 0.01], hi: [0.01, 0.01, 0.02]}, rate: 200000, start: "
            "0, end: 0.01, seed: 2, attempts: 50}",
            "", "[0, 0, 0]"));
  Simulation& s = *a.simulation;
  s.advance(600);
  const InsertionState& r = s.insertions.at(0);
  CHECK(r.count() == 2000);
  CHECK(r.inserted < 200); // random sequential placement jams near 38 % of 1e-6 m^3
  CHECK(r.inserted > 30);
  CHECK(r.failedSteps > 0);
  CHECK(worstOverlap(s, r.firstId, r.firstId + r.inserted) <= 0);
}

TEST_CASE("insertion: bad input is refused at its line and column") {
  const auto error = [](const std::string& rule) {
    try {
      test::harness().assemble(scene(rule));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string box = "box: {lo: [-0.01, -0.01, 0.03], hi: [0.01, 0.01, 0.05]}";
  CHECK_THAT(error("{model: bead, " + box + ", rate: 0, end: 0.1}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("> 0"));
  CHECK_THAT(error("{model: bead, " + box + ", mass_rate: -1, end: 0.1}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("> 0"));
  CHECK_THAT(error("{model: bead, box: {lo: [0, 0, 0], hi: [0.001, 0.01, 0.01]}, count: 10}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("cannot hold a body"));
  CHECK_THAT(error("{model: bead, " + box + ", count: 20000}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("more than random placement"));
  CHECK_THAT(error("{model: bead, " + box +
                   ", count: 10, distribution: {type: discrete, sizes: "
                   "[1e-3, 2e-3], number_fractions: [0.5, 0.6]}}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("sum to 1.1, not 1"));
  CHECK_THAT(error("{model: bead, " + box +
                   ", count: 10, distribution: {type: discrete, sizes: "
                   "[1e-3, 0], mass_fractions: [0.5, 0.5]}}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("> 0"));
  CHECK_THAT(error("{model: bead, " + box +
                   ", count: 10, distribution: {type: log-normal, "
                   "median: -1e-3, sigma: 0.2}}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("> 0"));
  CHECK_THAT(error("{model: bead, " + box + ", rate: 100}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("needs 'end'"));
  CHECK_THAT(error("{model: bead, disc: {centre: [0, 0, 0.05], normal: [0, 0, -1], radius: "
                   "0.01}, count: 5, velocity: [0, 0, 1]}"),
             Catch::Contains("test.yaml:17:") && Catch::Contains("positive component along"));
}
