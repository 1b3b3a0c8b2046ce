// Overlap relaxation before the run: a random fill with large overlaps (up to
// most of a radius) in an open-topped box ends with every overlap below 0.5 %
// of the radius, checked here from the positions, independently of the
// kernel's own measure; the run then starts at t = 0 with the initial
// velocities. Without relaxation the same fill stops at its first step.
#include "Harness.hpp"
#include "vedo/Error.hpp"
#include "vedo/Random.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace vedo;

namespace {

constexpr double kR = 0.005, kL = 0.06;
constexpr int kCount = 150; // solid fraction 0.36 in the box

std::string fill(bool relax) {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system:\n  dt: 2.0e-5\n  end_time: 1\n  fields: [{type: gravity, g: [0, 0, -9.81]}]\n";
  if (relax) y << "  relax: {steps: 20000, overlap: 0.005}\n";
  y << "models:\n  grain: {shape: sphere, radius: " << kR << ", density: 2500}\n"
    << "  wall: {shape: plane, behavior: fixed}\n"
    << "objects:\n"
    << "  - {model: wall, position: [0, 0, 0], axis: [0, 0, 1]}\n"
    << "  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}\n"
    << "  - {model: wall, position: [" << kL << ", 0, 0], axis: [-1, 0, 0]}\n"
    << "  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}\n"
    << "  - {model: wall, position: [0, " << kL << ", 0], axis: [0, -1, 0]}\n";
  std::uint64_t st = 12345;
  for (int k = 0; k < kCount; ++k) {
    Vec3 p;
    for (int d = 0; d < 3; ++d) p[d] = kR + (kL - 2 * kR) * uniform01(st);
    y << "  - {model: grain, position: [" << p.x() << ", " << p.y() << ", " << p.z() << "]"
      << (k == 0 ? ", velocity: [0.1, 0.2, 0.3]" : "") << "}\n";
  }
  y << "interactions:\n"
    << "  - between: [grain, grain]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.5}\n"
    << "  - between: [grain, wall]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.5}\n";
  return y.str();
}

// Largest overlap / radius among the grains and against the five walls.
double worstOverlap(const Simulation& s) {
  double worst = 0;
  std::vector<Vec3> x;
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    if (s.bodies.invMass[k] > 0) x.push_back(s.bodies.x[k]);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j)
      worst = std::max(worst, (2 * kR - (x[i] - x[j]).norm()) / kR);
    for (double gap : {x[i].z(), x[i].x(), kL - x[i].x(), x[i].y(), kL - x[i].y()})
      worst = std::max(worst, (kR - gap) / kR);
  }
  return worst;
}

} // namespace

TEST_CASE("relaxation: a random fill with large overlaps ends below 0.5 % of the radius") {
  Assembly a = test::harness().assemble(fill(true));
  Simulation& s = *a.simulation;
  const RelaxReport& r = s.relaxation();
  INFO("relaxation: " << r.steps << " steps, largest overlap " << r.initialOverlap << " -> "
                      << r.finalOverlap);
  REQUIRE(r.ran);
  CHECK(r.initialOverlap > 0.5);
  CHECK(r.finalOverlap <= 0.005);
  CHECK(r.steps < 20000);
  CHECK(worstOverlap(s) <= 0.005 + 1e-12);
  CHECK(worstOverlap(s) == Approx(r.finalOverlap).margin(1e-12));
  // The run itself starts untouched: t = 0, the given velocities, no work booked.
  CHECK(s.time() == 0);
  CHECK(s.stepIndex() == 0);
  CHECK(s.bodies.v[s.indexOf(6)] == Vec3(0.1, 0.2, 0.3));
  for (BodyId id = 7; id <= 5 + kCount; ++id) CHECK(s.bodies.v[s.indexOf(id)] == Vec3::Zero());
  CHECK(s.energies().exchanged == 0);
  // It settles under gravity without a fault.
  CHECK_NOTHROW(s.advance(5000));
  CHECK(worstOverlap(s) < 0.05);
}

TEST_CASE("relaxation: without it the same fill stops at its first step") {
  Assembly a = test::harness().assemble(fill(false));
  CHECK_FALSE(a.simulation->relaxation().ran);
  CHECK_THROWS_AS(a.simulation->advance(1), SimulationFault);
}

TEST_CASE("relaxation: vedo-sim reports it in the run summary") {
  namespace fs = std::filesystem;
  // Per process: another build tree may run this test at the same time.
  const fs::path dir =
      fs::temp_directory_path() / ("vedo-test-relax-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string yaml = fill(true);
  yaml.replace(yaml.find("end_time: 1"), 11, "end_time: 0.001");
  std::ofstream(dir / "relax.yaml") << yaml;
  const std::string cmd = std::string(VEDO_SIM) + " run --quiet --overwrite --output " +
                          (dir / "relax.h5").string() + " " + (dir / "relax.yaml").string();
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  REQUIRE(pclose(p) == 0);
  INFO(out);
  CHECK(out.find("relaxation before the run: ") != std::string::npos);
  CHECK(out.find("of the smaller radius (target 0.005)") != std::string::npos);
  CHECK(out.find("not reached") == std::string::npos);
  fs::remove_all(dir);
}
