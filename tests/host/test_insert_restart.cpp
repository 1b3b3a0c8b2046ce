// Restart in the middle of an insertion: the run continued from a checkpoint
// inserts exactly the bodies, at exactly the places, of the uninterrupted
// run (the inserter's state is the count of bodies in per rule; positions
// come from (seed, step, body)), and ends bit for bit where it ends.
#include "output/H5File.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace vedo::host;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("vedo-test-insert-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Beads (log-normal sizes) poured at 10 000 /s for 0.05 s through a face
// into a box of planes; frames (checkpoints) every 0.02 s up to 0.06 s. With
// `many`, a 6 cm box whose floor holds 4 704 beads from the start: above the
// 4 096 bodies from which the steps are split between threads (the fused
// rounds then stop at each insertion step).
void writeScenario(const fs::path& p, bool many) {
  const std::string h = many ? "0.03" : "0.015";
  std::ofstream(p)
      << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
      << "system:\n  dt: 2.0e-5\n  end_time: 0.06\n"
      << "  output: {file: fill.h5, every: 0.02, checkpoint: true}\n"
      << "  fields: [{type: gravity, g: [0, 0, -9.81]}]\n"
      << "models:\n  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads}\n"
      << "  wall: {shape: plane, behavior: fixed, group: walls}\n"
      << "objects:\n  - {model: wall, position: [0, 0, 0]}\n"
      << "  - {model: wall, position: [-" << h << ", 0, 0], axis: [1, 0, 0]}\n"
      << "  - {model: wall, position: [" << h << ", 0, 0], axis: [-1, 0, 0]}\n"
      << "  - {model: wall, position: [0, -" << h << ", 0], axis: [0, 1, 0]}\n"
      << "  - {model: wall, position: [0, " << h << ", 0], axis: [0, -1, 0]}\n"
      << (many ? "  - lattice: {model: bead, type: sc, origin: [-0.0277, -0.0277, 0.001], "
                 "spacing: 2.05e-3, count: [28, 28, 6]}\n"
               : "")
      << "insert:\n  - {model: bead, face: {centre: [0, 0, 0.03], normal: [0, 0, -1], "
         "half_length_x: 0.013, half_length_y: 0.013}, rate: 10000, start: 0.005, end: 0.055, "
         "velocity: [0, 0, -0.8], distribution: {type: log-normal, median: 1.2e-3, sigma: 0.2, "
         "min: 0.8e-3, max: 2e-3}, seed: 9}\n"
      << "interactions:\n"
      << "  - between: [beads, beads]\n    solver: hertz-mindlin\n"
      << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, "
         "friction: 0.5}\n"
      << "  - between: [beads, walls]\n    solver: hertz-mindlin\n"
      << "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, "
         "friction: 0.5}\n";
}

int run(const std::string& args, const fs::path& dir, int threads) {
  const std::string env = "OMP_NUM_THREADS=" + std::to_string(threads) + " ";
  const std::string cmd = "cd '" + dir.string() + "' && " + env + "'" + VEDO_SIM +
                          "' run --quiet " + args + " >/dev/null 2>'" +
                          (dir / "stderr.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

template <class T> std::vector<T> lastRows(const h5::File& f, const std::string& path) {
  h5::Dataset d = f.openDataset(path);
  return d.readRows<T>(d.dims().at(0) - 1, 1);
}

// Bitwise equality, NaN (a body not in yet) equal to NaN.
bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (!(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k])))) return false;
  return true;
}

void checkSplit(const std::string& name, int threads, bool many) {
  const fs::path dir = tempDir(name);
  writeScenario(dir / "fill.yaml", many);
  REQUIRE(run("fill.yaml", dir, threads) == 0);
  // Frame 1 is t = 0.02 s, in the middle of the insertion (0.005 - 0.055 s).
  REQUIRE(run("--restart fill.h5 --restart-frame 1", dir, threads) == 0);
  const h5::File a = h5::File::open((dir / "fill.h5").string());
  const h5::File b = h5::File::open((dir / "fill-restart.h5").string());
  const auto inA = a.openDataset("checkpoint/inserted").readRows<std::uint64_t>(1, 1);
  // 10 000 /s x 0.015 s = 150 due by the restart point, in batches (the
  // default): the last batch in is at most one batch (every x rate) behind.
  CHECK(inA.at(0) <= 150);
  CHECK(inA.at(0) > 100);
  CHECK(lastRows<std::uint64_t>(a, "checkpoint/inserted") ==
        lastRows<std::uint64_t>(b, "checkpoint/inserted"));
  CHECK(lastRows<std::uint64_t>(a, "checkpoint/inserted").at(0) == 500);
  for (const char* k : {"frames/position", "frames/velocity", "frames/angular_velocity",
                        "frames/orientation", "checkpoint/force", "checkpoint/counters"}) {
    INFO(k);
    CHECK(sameBits(lastRows<double>(a, k), lastRows<double>(b, k)));
  }
  CHECK(a.openGroup("insert").openGroup("0").attribute<std::uint64_t>("inserted_count") == 500);
  CHECK(a.openGroup("insert").openGroup("0").attribute<std::uint8_t>("complete") == 1);
  fs::remove_all(dir);
}

} // namespace

TEST_CASE("insertion restart: split in the middle of an insertion, bit-identical", "[restart]") {
  checkSplit("one", 1, false);
}

TEST_CASE("insertion restart: the same on 2 threads, 5 209 bodies (split stepping)", "[restart]") {
  checkSplit("two", 2, true);
}
