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
                            (dir / "chain-contacts.xmf").string() + "' 4 3 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
  } else {
    WARN("pvpython not found: ParaView check of the contact sidecar skipped");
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
