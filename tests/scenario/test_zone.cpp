// The zone of interest: bodies that leave it are removed, and what stays
// carries on exactly as if the removed bodies had never been there (id map,
// pair lists, contact history and bonds stay consistent).
#include "Harness.hpp"
#include "vedo/Error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <hdf5.h>
#include <sstream>
#include <unistd.h>
#include <vector>

using namespace vedo;

namespace {

// Three spheres sliding with friction on a small plate (their tangential
// springs carry history the whole time), a bonded pair resting on it, and,
// when `leavers`, four spheres and a bonded pair dropped beside the plate
// that fall out of the zone's bottom (z < -0.05) after about 0.1 s.
std::string scene(bool leavers) {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system:\n  dt: 2.0e-5\n  end_time: 1\n  fields: [{type: gravity, g: [0, 0, -9.81]}]\n"
    << "  zone: {lo: [-0.1, -0.1, -0.05], hi: [0.1, 0.1, 0.2]}\n"
    << "models:\n"
    << "  grain: {shape: sphere, radius: 0.005, density: 2500}\n"
    << "  link: {shape: sphere, radius: 0.005, density: 2500, group: chain}\n"
    << "  floor: {shape: plate, half_length_x: 0.04, half_length_y: 0.04, density: 0, behavior: "
       "fixed}\n"
    << "objects:\n"
    << "  - {model: floor, position: [0, 0, 0], id: 1}\n"
    << "  - {model: grain, position: [-0.02, 0, 0.005], velocity: [0.05, 0.01, 0], id: 2}\n"
    << "  - {model: grain, position: [0, 0.01, 0.005], velocity: [-0.03, 0, 0], "
       "angular_velocity: [0, 0, 5], id: 3}\n"
    << "  - {model: grain, position: [0.02, -0.01, 0.005], velocity: [0, 0.04, 0], id: 4}\n"
    << "  - {model: link, position: [0, -0.03, 0.005], id: 5}\n"
    << "  - {model: link, position: [0.0101, -0.03, 0.005], id: 6}\n";
  if (leavers) {
    for (int k = 0; k < 4; ++k)
      y << "  - {model: grain, position: [0.06, " << -0.03 + 0.02 * k << ", 0.01], id: " << 10 + k
        << "}\n";
    y << "  - {model: link, position: [-0.06, 0, 0.02], id: 20}\n"
      << "  - {model: link, position: [-0.06, 0, 0.0301], id: 21}\n";
  }
  y << "interactions:\n"
    << "  - between: [grain, grain]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.4}\n"
    << "  - between: [grain, floor]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.4}\n"
    << "  - between: [chain, floor]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 0.5, friction: 0.4}\n"
    << "  - between: [chain, chain]\n    solver: two-way-spring\n    params: {k: 100}\n"
    << "    bonds: {list: [[5, 6]" << (leavers ? ", [20, 21]" : "") << "]}\n";
  return y.str();
}

const InteractionGroup& bondGroup(const Simulation& s) {
  for (const auto& g : s.groups)
    if (g.bonded) return g;
  throw Error("no bonded group");
}

} // namespace

TEST_CASE("zone of interest: leavers are removed, the rest runs as if they never existed") {
  Assembly withA = test::harness().assemble(scene(true));
  Assembly aloneA = test::harness().assemble(scene(false));
  Simulation& with = *withA.simulation;
  Simulation& alone = *aloneA.simulation;
  REQUIRE(with.bodies.size() == 12);
  REQUIRE(bondGroup(with).bondIds.size() == 2);
  const Energies e0 = with.energies();
  with.advance(10000); // 0.2 s: the leavers are 0.2 m down
  alone.advance(10000);
  CHECK(with.removedCount() == 6);
  REQUIRE(with.bodies.size() == 6);
  for (BodyId id : {10u, 11u, 12u, 13u, 20u, 21u}) CHECK(with.indexOf(id) == kNoIndex);
  // The bond between two removed bodies went with them; the other stays.
  REQUIRE(bondGroup(with).bondIds.size() == 1);
  CHECK(bondGroup(with).bondIds[0] == std::make_pair(BodyId(5), BodyId(6)));
  // The models' body lists hold the kept bodies only.
  std::size_t listed = 0;
  for (const auto& m : with.motions) listed += m.bodies.size();
  CHECK(listed == with.bodies.size());
  // Every kept body is where it would be without the leavers: pairs, contact
  // history (the sliding spheres' tangential springs) and the bond survived
  // the removal. Only the order of force sums may differ (round-off).
  for (BodyId id = 1; id <= 6; ++id) {
    const Index a = with.indexOf(id), b = alone.indexOf(id);
    REQUIRE(a != kNoIndex);
    CHECK(with.bodies.id[a] == id);
    INFO("body " << id);
    CHECK((with.bodies.x[a] - alone.bodies.x[b]).norm() < 1e-12);
    CHECK((with.bodies.v[a] - alone.bodies.v[b]).norm() < 1e-10);
    CHECK((with.bodies.w[a] - alone.bodies.w[b]).norm() < 1e-8);
  }
  CHECK(with.contactCount() == alone.contactCount());
  // The leavers took their energy with them, booked as exchanged: the
  // balance closes as well as in the run without them.
  const auto balance = [](const Simulation& s) {
    const Energies e = s.energies();
    return e.total() + e.dissipated - e.exchanged;
  };
  Assembly fresh = test::harness().assemble(scene(false));
  const double driftAlone = std::abs(balance(alone) - balance(*fresh.simulation));
  const double driftWith = std::abs(balance(with) - (e0.total() + e0.dissipated - e0.exchanged));
  INFO("energy balance drift: with leavers " << driftWith << " J, without " << driftAlone << " J");
  CHECK(driftWith < 2 * driftAlone + 1e-9);
  CHECK(with.energies().exchanged < 0);
}

TEST_CASE("zone of interest: bodySteps sums the bodies each step moved, in fused runs too") {
  // Step by step, the count before a step is the count that step moves (the
  // zone removes leavers at the rebuild after the motion).
  Assembly single = test::harness().assemble(scene(true));
  Assembly fused = test::harness().assemble(scene(true));
  Simulation& s1 = *single.simulation;
  Simulation& s2 = *fused.simulation;
  std::uint64_t expected = 0;
  for (int k = 0; k < 10000; ++k) {
    expected += s1.bodies.size();
    s1.advance(1);
  }
  s2.advance(10000);
  REQUIRE(s1.removedCount() == 6);
  CHECK(s1.bodySteps() == expected);
  CHECK(s2.bodySteps() == expected);
  // Between the final count times the steps and the initial one: the leavers
  // were stepped until they left.
  CHECK(expected > 10000u * 6u);
  CHECK(expected < 10000u * 12u);
}

TEST_CASE("zone of interest: bodies placed outside go at once; walls outside stay") {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: 1.0e-5, end_time: 1, zone: {lo: [0, 0, 0], hi: [1, 1, 1]}}\n"
    << "models:\n  grain: {shape: sphere, radius: 0.01, density: 1000}\n"
    << "  wall: {shape: plane, behavior: fixed}\n"
    << "objects:\n  - {model: grain, position: [0.5, 0.5, 0.5]}\n"
    << "  - {model: grain, position: [1.5, 0.5, 0.5]}\n"
    << "  - {model: grain, position: [0.5, -0.2, 0.5]}\n"
    << "  - {model: wall, position: [0, 0, -1]}\n"
    << "interactions:\n  - between: [grain, wall]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4}\n";
  Assembly a = test::harness().assemble(y.str());
  CHECK(a.simulation->removedCount() == 2);
  CHECK(a.simulation->bodies.size() == 2);
  CHECK(a.simulation->indexOf(1) != kNoIndex);
  CHECK(a.simulation->indexOf(4) != kNoIndex);
}

TEST_CASE("zone of interest: an empty box is refused at its line") {
  const std::string yaml = "vedo: 1\nplugins: [spheres]\n"
                           "system:\n  dt: 1.0e-4\n  end_time: 1\n"
                           "  zone: {lo: [0, 0, 0], hi: [1, 0, 1]}\n"
                           "models:\n  grain: {shape: sphere, radius: 0.01, density: 1000}\n"
                           "objects:\n  - {model: grain, position: [0.5, 0.5, 0.5]}\n";
  try {
    test::harness().assemble(yaml);
    FAIL("accepted an empty zone");
  } catch (const InputError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("test.yaml:6") != std::string::npos);
    CHECK(m.find("hi > lo") != std::string::npos);
  }
}

namespace {

std::vector<double> readDoubles(hid_t f, const char* path) {
  const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  REQUIRE(d >= 0);
  const hid_t sp = H5Dget_space(d);
  std::vector<double> out(std::size_t(H5Sget_simple_extent_npoints(sp)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(sp);
  H5Dclose(d);
  return out;
}

} // namespace

// Through vedo-sim: the run summary reports the count, the result file holds
// it per frame (/series/removed) and the removed bodies' rows are NaN.
TEST_CASE("zone of interest: vedo-sim reports the removed bodies, the file stores them") {
  namespace fs = std::filesystem;
  // Per process: another build tree may run this test at the same time.
  const fs::path dir = fs::temp_directory_path() / ("vedo-test-zone-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string yaml = scene(true);
  yaml.replace(yaml.find("end_time: 1"), 11, "end_time: 0.2\n  output: {every: 0.05}");
  std::ofstream(dir / "zone.yaml") << yaml;
  const std::string cmd = std::string(VEDO_SIM) + " run --quiet --overwrite --output " +
                          (dir / "zone.h5").string() + " " + (dir / "zone.yaml").string();
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  REQUIRE(pclose(p) == 0);
  INFO(out);
  CHECK(out.find("zone of interest [-0.1, -0.1, -0.05] - [0.1, 0.1, 0.2]: 6 bodies removed") !=
        std::string::npos);
  const hid_t f = H5Fopen((dir / "zone.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const auto removed = readDoubles(f, "/series/removed");
  REQUIRE(removed.size() == 5); // t = 0, 0.05, ..., 0.2
  CHECK(removed.front() == 0);
  CHECK(removed.back() == 6);
  const auto x = readDoubles(f, "/frames/position");
  REQUIRE(x.size() == 5 * 12 * 3);
  const std::size_t last = 4 * 12 * 3;
  for (std::size_t row = 0; row < 12; ++row) { // rows in id order: 1..6 stay, 10..13, 20, 21 go
    INFO("row " << row);
    CHECK(std::isnan(x[last + 3 * row]) == (row >= 6));
    CHECK(!std::isnan(x[3 * row])); // all there at t = 0
  }
  H5Fclose(f);
  fs::remove_all(dir);
}
