// The default scenario keeps its beads in the box. Until the plates' in-plane
// turn followed a rule (host/src/scenario/BodyFrame.hpp), the two x-facing
// side plates of scenarios/quickstart.yaml stood 0.01-0.05 m high and 1,192
// of the 2,000 beads ran out under them during the 0.3 s run. The same plates
// turned back that way with x_axis show that the reduced run below sees the
// leak, and the wall-gap check warns of it before any step.
#include "Harness.hpp"
#include "run/WallGaps.hpp"
#include "vedo/Error.hpp"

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

TEST_CASE("axis: the in-plane turn follows the documented rule; x_axis overrides it") {
  const auto frame = [](const std::string& placement) {
    const std::string y =
        "vedo: 1\nplugins: [spheres, walls]\nsystem: {dt: 1.0e-5, end_time: 1.0e-4}\n"
        "models:\n  p: {shape: plate, half_length_x: 0.02, half_length_y: 0.03, density: 0, "
        "behavior: fixed}\n  b: {shape: sphere, radius: 1.0e-3, density: 1000}\n"
        "objects:\n  - {model: b, position: [0, 0, 0.5]}\n  - {model: p, position: [0, 0, 0], " +
        placement + "}\n";
    Assembly a = test::harness().assemble(y);
    const Simulation& s = *a.simulation;
    return s.bodies.q[s.indexOf(2)].toRotationMatrix().eval();
  };
  // Walls facing x or y: local y (half_length_y) runs up, local z is the axis.
  for (const char* axis : {"[1, 0, 0]", "[-1, 0, 0]", "[0, 1, 0]", "[0, -1, 0]", "[1, 1, 0]"}) {
    INFO(axis);
    const Mat3 r = frame(std::string("axis: ") + axis);
    CHECK((r.col(1) - Vec3::UnitZ()).norm() < 1e-12);
    CHECK(r.col(0).z() == Approx(0).margin(1e-12));
    CHECK(r.determinant() == Approx(1));
  }
  // A tilted wall: local y up the slope; horizontal ones: local x = global x.
  const Mat3 tilt = frame("axis: [-0.8, 0, 0.6]");
  CHECK((tilt.col(1) - Vec3(0.6, 0, 0.8)).norm() < 1e-12);
  CHECK((frame("axis: [0, 0, -1]").col(0) - Vec3::UnitX()).norm() < 1e-12);
  CHECK((frame("axis: [0, 0, 1]") - Mat3::Identity()).norm() < 1e-12);
  // x_axis: projected on the plane of the plate.
  const Mat3 x = frame("axis: [1, 0, 0], x_axis: [0.3, 0, -1]");
  CHECK((x.col(0) - Vec3(0, 0, -1)).norm() < 1e-12);
  CHECK((x.col(2) - Vec3::UnitX()).norm() < 1e-12);
  const auto error = [&](const std::string& placement) {
    try {
      frame(placement);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("x_axis: [1, 0, 0]"),
             Catch::Contains("test.yaml:9:") && Catch::Contains("give 'axis' too"));
  CHECK_THAT(error("axis: [0, 0, 1], x_axis: [0, 0, 2]"),
             Catch::Contains("test.yaml:9:") && Catch::Contains("parallel"));
}
