// The contact network in the result file: /contacts holds, per frame, every
// contact with its bodies, point, normal, force and overlap, and the
// <run>-contacts.xmf sidecar draws them as lines in ParaView.
#include "Harness.hpp"
#include "output/H5File.hpp"
#include "output/ResultWriter.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <unistd.h>

using namespace vedo;
namespace fs = std::filesystem;

namespace {

// Four spheres of radius 0.01 in a row, 0.019 apart: three contacts of
// overlap 0.001 with a linear spring kn = 1e4 (10 N each) at t = 0.
std::string chain(bool contacts) {
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, contact-laws]\n"
    << "system: {dt: 1.0e-6, end_time: 2.0e-5, output: {every: 1.0e-5"
    << (contacts ? ", contacts: true" : "") << "}}\n"
    << "models:\n  bead: {shape: sphere, radius: 0.01, density: 1000, group: beads}\n"
    << "objects:\n";
  for (int k = 0; k < 4; ++k) y << "  - {model: bead, position: [" << 0.019 * k << ", 0, 0]}\n";
  y << "interactions:\n  - between: [beads, beads]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1.0e4, restitution: 1, friction: 0.5}\n";
  return y.str();
}

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vedo-test-contacts-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

} // namespace

TEST_CASE("contact network: /contacts holds each frame's contacts", "[output]") {
  Assembly a = test::harness().assemble(chain(true));
  Simulation& sim = *a.simulation;
  REQUIRE(sim.capturesContacts());
  const fs::path dir = tempDir("layout");
  const std::string path = (dir / "chain.h5").string();
  {
    host::ResultWriter out(path, sim, "");
    out.write(sim);
    for (int f = 0; f < 2; ++f) {
      sim.advance(sim.outputInterval());
      out.write(sim);
    }
  }
  host::h5::File f = host::h5::File::open(path);
  const auto count = f.openDataset("contacts/count").read<std::uint64_t>();
  const auto offset = f.openDataset("contacts/offset").read<std::uint64_t>();
  REQUIRE(count.size() == 3);
  CHECK(count == std::vector<std::uint64_t>{3, 3, 3});
  CHECK(offset == std::vector<std::uint64_t>{0, 3, 6});
  const auto ids = f.openDataset("contacts/body_ids").read<std::uint64_t>();
  const auto rows = f.openDataset("contacts/rows").read<std::int64_t>();
  const auto force = f.openDataset("contacts/force").read<double>();
  const auto overlap = f.openDataset("contacts/overlap").read<double>();
  const auto point = f.openDataset("contacts/point").read<double>();
  REQUIRE(ids.size() == 18);
  // Frame 0: each neighbour pair once, at overlap 0.001, 10 N along x,
  // the point half-way into the overlap.
  for (std::size_t k = 0; k < 3; ++k) {
    const std::uint64_t i = ids[2 * k], j = ids[2 * k + 1];
    CHECK((i > j ? i - j : j - i) == 1);
    CHECK(std::uint64_t(rows[2 * k]) == i - 1); // dense ids: row = id - 1
    CHECK(overlap[k] == Approx(0.001).epsilon(1e-9));
    CHECK(std::abs(force[3 * k]) == Approx(10).epsilon(1e-9));
    CHECK(force[3 * k + 1] == Approx(0).margin(1e-12));
    // The force pushes the first body away from the second.
    CHECK(force[3 * k] * (double(i) - double(j)) > 0);
    const double mid = 0.019 * (double(std::min(i, j)) - 1) + 0.0095;
    CHECK(point[3 * k] == Approx(mid).margin(1e-3));
  }
  CHECK(fs::exists(dir / "chain-contacts.xmf"));
  if (std::system("command -v pvpython >/dev/null 2>&1") == 0) {
    const std::string cmd = "pvpython '" + std::string(VEDO_SOURCE_DIR) +
                            "/tests/host/pvpython_contacts_check.py' '" +
                            (dir / "chain-contacts.xmf").string() + "' 3 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  } else {
    WARN("pvpython not found: ParaView check of the contact sidecar skipped");
  }
  fs::remove_all(dir);
}

TEST_CASE("contact network: half lines end at the contact point, across a periodic boundary and "
          "at a wall",
          "[output]") {
  // Two spheres of radius 0.01 touching across the periodic x boundary of a
  // 0.1 m box (image distance 0.019), and one resting 0.0005 deep on a floor
  // plane whose reference point is the origin.
  const std::string yaml =
      "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
      "system: {dt: 1.0e-6, end_time: 1.0e-5, output: {every: 1.0e-5, contacts: true},\n"
      "  periodic: {axes: [x], lo: [0, -1, -1], hi: [0.1, 1, 1]}}\n"
      "models:\n  bead: {shape: sphere, radius: 0.01, density: 1000, group: beads}\n"
      "  floor: {shape: plane, behavior: fixed, group: walls}\n"
      "objects:\n  - {model: bead, position: [0.0095, 0, 0.05]}\n"
      "  - {model: bead, position: [0.0905, 0, 0.05]}\n"
      "  - {model: bead, position: [0.05, 0, 0.0095]}\n"
      "  - {model: floor, position: [0, 0, 0], axis: [0, 0, 1]}\n"
      "interactions:\n  - between: [beads, beads]\n    solver: spring-dashpot-friction\n"
      "    params: {kn: 1.0e4}\n  - between: [beads, walls]\n    solver: spring-dashpot-friction\n"
      "    params: {kn: 1.0e4}\n";
  Assembly a = test::harness().assemble(yaml);
  Simulation& sim = *a.simulation;
  const fs::path dir = tempDir("halves");
  const std::string path = (dir / "halves.h5").string();
  {
    host::ResultWriter out(path, sim, "");
    out.write(sim);
  }
  host::h5::File f = host::h5::File::open(path);
  const auto ids = f.openDataset("contacts/body_ids").read<std::uint64_t>();
  const auto point = f.openDataset("contacts/point").read<double>();
  const auto ends = f.openDataset("contacts/ends").read<double>();
  const auto nodes = f.openDataset("contacts/line_nodes").read<std::int64_t>();
  REQUIRE(ids.size() == 4); // two contacts
  REQUIRE(ends.size() == 2 * 12);
  CHECK(nodes == std::vector<std::int64_t>{0, 1, 2, 3});
  const auto at = [&](std::size_t k, int e) {
    return Vec3(ends[12 * k + std::size_t(3 * e)], ends[12 * k + std::size_t(3 * e) + 1],
                ends[12 * k + std::size_t(3 * e) + 2]);
  };
  for (std::size_t k = 0; k < 2; ++k) {
    const Vec3 p(point[3 * k], point[3 * k + 1], point[3 * k + 2]);
    INFO("contact " << k << " between bodies " << ids[2 * k] << " and " << ids[2 * k + 1]);
    CHECK((at(k, 1) - p).norm() < 1e-12); // the first half ends at the point
    const bool wall = ids[2 * k] == 4 || ids[2 * k + 1] == 4;
    if (wall) {
      // The wall's half shrinks to the contact point: nothing ends at the
      // plane's reference point (the origin), the bead's half is one radius.
      for (int e = 0; e < 4; ++e) CHECK(at(k, e).norm() > 0.04);
      CHECK(p.z() == Approx(0).margin(1e-3));
      const int bead = ids[2 * k] == 4 ? 3 : 0, wallHalf = bead == 0 ? 2 : 0;
      CHECK((at(k, bead) - Vec3(0.05, 0, 0.0095)).norm() < 1e-9);
      CHECK((at(k, wallHalf) - at(k, wallHalf + 1)).norm() < 1e-12);
    } else {
      // Across the boundary: each half stays within its own sphere (the
      // line between the centres would cross the whole box).
      CHECK((at(k, 0) - at(k, 1)).norm() < 0.0101);
      CHECK((at(k, 2) - at(k, 3)).norm() < 0.0101);
      CHECK(std::abs(at(k, 1).x() - at(k, 2).x()) == Approx(0.1).margin(1e-9));
      CHECK((at(k, 1).x() < 0.001 || at(k, 1).x() > 0.099));
    }
  }
  if (std::system("command -v pvpython >/dev/null 2>&1") == 0) {
    const std::string cmd = "pvpython '" + std::string(VEDO_SOURCE_DIR) +
                            "/tests/host/pvpython_contacts_check.py' '" +
                            (dir / "halves-contacts.xmf").string() + "' 2 0,0,0 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  } else {
    WARN("pvpython not found: ParaView check of the half lines skipped");
  }
  fs::remove_all(dir);
}

TEST_CASE("contact network: not written unless asked for", "[output]") {
  Assembly a = test::harness().assemble(chain(false));
  CHECK_FALSE(a.simulation->capturesContacts());
  const fs::path dir = tempDir("off");
  const std::string path = (dir / "chain.h5").string();
  {
    host::ResultWriter out(path, *a.simulation, "");
    out.write(*a.simulation);
  }
  CHECK_FALSE(host::h5::File::open(path).exists("contacts"));
  CHECK_FALSE(fs::exists(dir / "chain-contacts.xmf"));
  fs::remove_all(dir);
}
