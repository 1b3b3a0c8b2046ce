// The default scenario keeps its beads in the box. Until the plates' in-plane
// turn followed a rule (host/src/scenario/BodyFrame.hpp), the two x-facing
// side plates of scenarios/quickstart.yaml stood 0.01-0.05 m high and 1,192
// of the 2,000 beads ran out under them during the 0.3 s run. The same plates
// turned back that way with x_axis show that the reduced run below sees the
// leak, and the wall-gap check warns of it before any step.
#include "Harness.hpp"
#include "run/WallGaps.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

using namespace vedo;

namespace {

std::string quickstart() {
  std::ifstream in(std::string(VEDO_SOURCE_DIR) + "/scenarios/quickstart.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The x-facing plates as the shortest-arc rotation used to turn them
// (half_length_x along z), which is what left the gap under them.
std::string leaky(std::string text) {
  text = replaced(text, "axis: [1, 0, 0]}", "axis: [1, 0, 0], x_axis: [0, 0, -1]}");
  return replaced(text, "axis: [-1, 0, 0]}", "axis: [-1, 0, 0], x_axis: [0, 0, 1]}");
}

// Beads whose centre is outside the box the plates and the floor close
// (|x|, |y| < 0.012 m, z > 0).
std::size_t outside(const Simulation& s) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    if (!(s.bodies.invMass[k] > 0)) continue;
    const Vec3& x = s.bodies.x[k];
    if (std::abs(x.x()) > 0.012 || std::abs(x.y()) > 0.012 || x.z() < 0) ++n;
  }
  return n;
}

// The first kSteps of the 0.3 s run (dt = 2e-5 s). In the full runs (vedo-sim
// run, one thread, frames every 0.01 s) the leaky box had its first beads out
// at 0.06 s, 419 at 0.1 s and 1,168 at 0.3 s (the issue counted 1,192 with the
// shortest-arc turn; the same geometry); the fixed box had none out at any of
// the 31 frames. The leak runs at ~10 beads per ms from 0.06 s on, so the
// reduced run sees it well above kLeakedEarly on any thread count.
constexpr std::uint64_t kSteps = 5000; // 0.1 s
constexpr std::size_t kLeakedEarly = 100;

} // namespace

TEST_CASE("quickstart: every bead stays in the box") {
  Assembly a = test::harness().assemble(quickstart());
  Simulation& s = *a.simulation;
  REQUIRE(s.bodies.size() == 2006);
  CHECK(host::wallGaps(s).empty());
  s.advance(kSteps);
  CHECK(outside(s) == 0);
}

TEST_CASE("quickstart: the plates turned the old way leak, and the check says so") {
  Assembly a = test::harness().assemble(leaky(quickstart()));
  Simulation& s = *a.simulation;
  const auto gaps = host::wallGaps(s);
  // One bottom edge per x-facing plate, 0.01 m above the floor; beads are 2 mm.
  REQUIRE(gaps.size() == 2);
  for (const auto& g : gaps) {
    CHECK(g.gap == Approx(0.01).margin(1e-9));
    CHECK(g.smallest == Approx(0.002));
    CHECK(g.edgePoint.z() == Approx(0.01).margin(1e-9));
  }
  s.advance(kSteps);
  CHECK(outside(s) >= kLeakedEarly);
}
