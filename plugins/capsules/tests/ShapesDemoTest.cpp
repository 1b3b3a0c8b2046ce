// scenarios/shapes-demo.yaml, shortened (fewer beads, 0.1 s): it assembles
// with every new shape and detector, beads leave the hopper only through the
// outlet's hole, and the mobile capsules stay on the bars they lie across.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

using namespace vedo;

TEST_CASE("shapes demo: beads leave the hopper through the hole only, capsules stay on the bars") {
  std::ifstream in(std::string(VEDO_SOURCE_DIR) + "/scenarios/shapes-demo.yaml");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  // A third of the beads, the first 0.1 s: the first beads pass the outlet.
  std::string yaml = std::regex_replace(text.str(), std::regex("count: 1200"), "count: 400");
  yaml = std::regex_replace(yaml, std::regex("end_time: [0-9.e-]+"), "end_time: 0.1");
  REQUIRE(yaml != text.str());
  static bool loaded = false;
  if (!loaded) {
    test::harness().loader().load("capsules", SourceLoc{"test", 0, 0});
    loaded = true;
  }
  Assembly a = test::harness().assemble(yaml);
  Simulation& s = *a.simulation;
  // The outlet plate: top face at 0.073, bottom at 0.067, hole radius 0.01.
  const double bottom = 0.067, hole = 0.01, bead = 1.5e-3;
  std::size_t passed = 0;
  while (s.time() < 0.1) s.step();
  for (Index k = 0; k < s.bodies.size(); ++k) {
    if (s.bodies.radius[k] != bead) continue;
    const Vec3& x = s.bodies.x[k];
    if (x.z() > bottom - bead) continue;
    ++passed;
    // Falling from the outlet, a bead is still within reach of the hole's
    // column until it meets the bars.
    if (x.z() > 0.04) CHECK(std::hypot(x.x(), x.y()) < hole + 0.005);
  }
  CHECK(passed > 10);
  // The three rods (the mobile capsules, ids after the 400 beads and the
  // eight fixed bodies) still lie on the bars: 3 mm + 2.5 mm above their axes.
  int rods = 0;
  for (Index k = 0; k < s.bodies.size(); ++k) {
    if (s.bodies.invMass[k] == 0 || s.bodies.radius[k] == bead) continue;
    ++rods;
    CHECK(s.bodies.x[k].z() == Approx(0.03 + 0.0055).margin(2e-4));
  }
  CHECK(rods == 3);
}
