// vedo-sim as a user meets it: each broken scenario exits non-zero with
// file:line:column and the closest valid names, bad command lines exit 2, a
// run that blows up exits 3 and Ctrl-C exits 130, both leaving a readable
// result file with the frames written so far.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <regex>
#include <string>

using vedo::test::has;
using vedo::test::resultFrames;
using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

// A small valid scenario; each error test changes one token of it.
const std::string kValid = vedo::test::beadOverFloor("1.0e-3");

// kValid with the first `from` after `anchor` replaced by `to`.
std::string edit(const std::string& anchor, const std::string& from, const std::string& to) {
  std::string s = kValid;
  const auto a = s.find(anchor);
  REQUIRE(a != std::string::npos);
  const auto p = s.find(from, a);
  REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

// "file:line:column" of the first occurrence of `token` (after `anchor`).
std::string locationOf(const std::string& file, const std::string& text, const std::string& token,
                       const std::string& anchor = "") {
  const auto p = text.find(token, text.find(anchor));
  REQUIRE(p != std::string::npos);
  const auto lineStart = text.rfind('\n', p);
  const auto line = std::count(text.begin(), text.begin() + long(p), '\n') + 1;
  const auto column = p - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

struct Checked {
  std::string file, text;
  vedo::test::ProcResult r;
};

// Writes the scenario and runs `vedo-sim check` on it; also `run`, which
// must refuse the same input in the same way before writing anything.
Checked checkScenario(const TempDir& dir, const std::string& text) {
  Checked c{dir.write("scenario.yaml", text), text, {}};
  c.r = vedoSim({"check", c.file}, dir.path().string());
  const auto run = vedoSim({"run", "--quiet", c.file}, dir.path().string());
  CHECK(run.code == c.r.code);
  CHECK(run.err == c.r.err);
  CHECK(resultFrames(dir.file("out.h5")) == -1);
  return c;
}

// The common part of every refused-scenario test.
void expectInputError(const Checked& c, const std::string& location,
                      const std::vector<std::string>& parts) {
  INFO("stderr: " << c.r.err);
  CHECK(c.r.signal == 0);
  CHECK(c.r.code == 1);
  CHECK(has(c.r.err, location + ": "));
  for (const auto& p : parts) CHECK(has(c.r.err, p));
}

} // namespace

TEST_CASE("check accepts the valid scenario and exits 0") {
  TempDir dir("vedo-cli");
  const auto f = dir.write("scenario.yaml", kValid);
  const auto r = vedoSim({"check", f}, dir.path().string());
  INFO(r.all());
  CHECK(r.signal == 0);
  CHECK(r.code == 0);
  CHECK(has(r.out, f + ": ok"));
}

TEST_CASE("a misspelled plugin is located and the closest plugin suggested") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("plugins:", "spheres", "spheers"));
  expectInputError(c, locationOf(c.file, c.text, "spheers"),
                   {"plugin 'spheers' not found", "did you mean 'spheres'?"});
}

TEST_CASE("a misspelled shape is located and the closest shape suggested") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("bead:", "sphere", "shpere"));
  expectInputError(c, locationOf(c.file, c.text, "shpere"),
                   {"'shpere'", "did you mean 'sphere'?", "allowed: "});
}

TEST_CASE("a misspelled contact law is located and the closest law suggested") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("solver:", "hertz-mindlin", "hertz-mindlen"));
  expectInputError(c, locationOf(c.file, c.text, "hertz-mindlen"),
                   {"'hertz-mindlen'", "did you mean 'hertz-mindlin'?", "spring-dashpot-friction"});
}

TEST_CASE("an unknown group in between is located and the closest group suggested") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("between:", "walls", "wals"));
  expectInputError(c, locationOf(c.file, c.text, "wals"),
                   {"'wals'", "did you mean 'walls'?", "beads"});
}

TEST_CASE("a misspelled parameter is located and the closest parameter suggested") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("params:", "youngs_modulus", "youngs_modulos"));
  // The reader keeps the value's position for parameters, so a misspelled
  // name is located at its value on the same line; the key would be better.
  const std::string key = locationOf(c.file, c.text, "youngs_modulos");
  const std::string value = locationOf(c.file, c.text, "5.0e6", "youngs_modulos");
  expectInputError(c, has(c.r.err, key + ": ") ? key : value,
                   {"'youngs_modulos'", "did you mean 'youngs_modulus'?", "poisson_ratio"});
}

TEST_CASE("an out-of-range parameter is located and the allowed range named") {
  TempDir dir("vedo-cli");
  const auto c = checkScenario(dir, edit("params:", "restitution: 0.5", "restitution: -0.5"));
  expectInputError(c, locationOf(c.file, c.text, "-0.5"),
                   {"'restitution'", "-0.5", "out of range", "allowed (0, 1]"});
}

TEST_CASE("malformed YAML (an unclosed bracket) is located") {
  TempDir dir("vedo-cli");
  const auto c =
      checkScenario(dir, edit("objects:", "position: [0, 0, 0]}", "position: [0, 0, 0}"));
  INFO("stderr: " << c.r.err);
  CHECK(c.r.signal == 0);
  CHECK(c.r.code == 1);
  // yaml-cpp finds the fault where the flow collection fails to close; any
  // line from the bad one on is fair, but the file and a position must be given.
  std::smatch m;
  REQUIRE(std::regex_search(
      c.r.err, m,
      std::regex(std::regex_replace(c.file, std::regex("[.]"), "\\.") + ":([0-9]+):([0-9]+): ")));
  CHECK(std::stoi(m[1]) >= 12);
}

TEST_CASE("a missing scenario file is named") {
  TempDir dir("vedo-cli");
  const auto r = vedoSim({"check", dir.file("nope.yaml")}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 1);
  CHECK(has(r.err, dir.file("nope.yaml")));
}

TEST_CASE("plugins lists the shipped plugins and parameter names with units") {
  TempDir dir("vedo-cli");
  const auto r = vedoSim({"plugins"}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 0);
  for (const char* p : {"\nspheres ", "\nwalls ", "\ncontact-laws ", "shape sphere:",
                        "shape plane:", "shape plate:", "shape cylinder:", "solver hertz-mindlin:"})
    CHECK(has(r.out, p));
  // Name and unit on one line, as the table prints them.
  CHECK(std::regex_search(r.out, std::regex("\n +youngs_modulus +Pa ")));
  CHECK(std::regex_search(r.out, std::regex("\n +restitution +- ")));
  CHECK(std::regex_search(r.out, std::regex("\n +radius +m ")));
  CHECK(std::regex_search(r.out, std::regex("\n +k +N/m ")));
}

TEST_CASE("bad command lines exit with code 2 and say why") {
  TempDir dir("vedo-cli");
  const auto f = dir.write("scenario.yaml", kValid);
  {
    const auto r = vedoSim({"rnu", f}, dir.path().string());
    INFO(r.all());
    CHECK(r.code == 2);
    CHECK(has(r.err, "unknown command 'rnu'"));
    CHECK(has(r.err, "did you mean 'run'?"));
  }
  {
    const auto r = vedoSim({"run", "--frobnicate", f}, dir.path().string());
    INFO(r.all());
    CHECK(r.code == 2);
    CHECK(has(r.err, "unknown option '--frobnicate'"));
  }
  {
    const auto r = vedoSim({"run", "--progress", "sometimes", f}, dir.path().string());
    CHECK(r.code == 2);
  }
  {
    const auto r = vedoSim({"run"}, dir.path().string());
    CHECK(r.code == 2);
  }
  {
    const auto r = vedoSim({}, dir.path().string());
    CHECK(r.code == 2);
  }
  CHECK(resultFrames(dir.file("out.h5")) == -1); // none of them ran anything
}

TEST_CASE(
    "a run that blows up exits 3 naming the time and the bodies, and its file stays readable") {
  TempDir dir("vedo-cli");
  // Bodies approach by 1e-3 m per step of 1e-5 s against a spring with a
  // contact period of ~1e-8 s: the step that finds the contact finds it 0.7
  // radius deep, past max_overlap_ratio (0.5). Four frames precede it.
  const auto f = dir.write("blowup.yaml", R"(vedo: 1
plugins: [spheres, contact-laws]
system:
  dt: 1.0e-5
  end_time: 1.0e-2
  output: {file: blowup.h5, every: 2.0e-5}
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
objects:
  - {model: bead, id: 7, position: [-4.65e-3, 0, 0], velocity: [50, 0, 0]}
  - {model: bead, id: 8, position: [4.65e-3, 0, 0], velocity: [-50, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: one-way-spring
    params: {k: 1.0e12}
)");
  const auto r = vedoSim({"run", "--quiet", f}, dir.path().string());
  INFO(r.all());
  CHECK(r.signal == 0);
  CHECK(r.code == 3);
  CHECK(has(r.err, "simulation stopped"));
  CHECK(std::regex_search(r.err, std::regex("t = [0-9.e+-]+ s")));
  CHECK(std::regex_search(r.err, std::regex("bodies [78] and [78]")));
  CHECK(has(r.err, "blowup.h5"));
  CHECK(resultFrames(dir.file("blowup.h5")) >= 2);
}

TEST_CASE("the run summary: particle-steps of the bodies stepped, total energy and its balance") {
  TempDir dir("vedo-cli");
  // Two beads of m = 2500 * 4/3 pi (1e-3)^3 kg in free fall, no contacts. The
  // lower one starts at -1 m/s and leaves the zone (z < -0.05) at t = 9.553e-3 s
  // (-0.04 - t - 4.905 t^2 = -0.05), in step 96 of 1000.
  const auto f = dir.write("fall.yaml", R"(vedo: 1
plugins: [spheres]
system:
  dt: 1.0e-4
  end_time: 0.1
  output: {file: fall.h5, every: 0.05}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
  zone: {lo: [-1, -1, -0.05], hi: [1, 1, 1]}
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500}
objects:
  - {model: bead, position: [0, 0, 0.5]}
  - {model: bead, position: [0.1, 0, -0.04], velocity: [0, 0, -1]}
)");
  const auto r = vedoSim({"run", "--quiet", f}, dir.path().string());
  INFO(r.all());
  REQUIRE(r.code == 0);
  std::smatch m;
  REQUIRE(
      std::regex_search(r.out, m, std::regex("particle-steps/s \\(([0-9]+) particle-steps\\)")));
  // 1000 steps of the upper bead and the 96 of the lower one (it goes at the
  // first neighbour rebuild past the zone; the skin is crossed every ~2 steps),
  // not 1000 x the one body left.
  const long n = std::stol(m[1]);
  CHECK(n >= 1096);
  CHECK(n <= 1100);
  // Left: the upper bead's m g z at rest (constant acceleration: velocity
  // Verlet keeps this energy to round-off), and the leaver's energy booked as
  // exchanged, so the balance closes.
  const double mass = 2500 * 4.0 / 3.0 * 3.141592653589793 * 1e-9;
  const std::regex balance("energy balance: total ([-0-9.e+]+) J \\(start ([-0-9.e+]+) J\\), "
                           "exchanged ([-0-9.e+]+) J, error ([-0-9.e+]+) J \\(([-0-9.e+]+) %");
  REQUIRE(std::regex_search(r.out, m, balance));
  CHECK(std::stod(m[1]) == Approx(mass * 9.81 * 0.5).epsilon(1e-5));
  CHECK(std::stod(m[2]) == Approx(mass * 9.81 * (0.5 - 0.04) + 0.5 * mass).epsilon(1e-5));
  CHECK(std::stod(m[3]) < 0);
  CHECK(std::abs(std::stod(m[5])) < 1e-6);
}

TEST_CASE("Ctrl-C stops a run with exit code 130 and keeps the frames so far") {
  TempDir dir("vedo-cli");
  // 2 000 beads falling for far longer than the test waits.
  const auto f = dir.write("long.yaml", R"(vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 2.0e-5
  end_time: 100
  output: {file: long.h5, every: 2.0e-4}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - lattice: {model: bead, type: sc, origin: [-0.0099, -0.0099, 0.002], spacing: 2.2e-3, count: [10, 10, 20]}
  - {model: floor, position: [0, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
)");
  // The result file appears once the run has started (signal handler set):
  // Ctrl-C one second later.
  const auto r =
      vedoSim({"run", "--progress", "never", f}, dir.path().string(), 1.0, dir.file("long.h5"));
  INFO(r.all());
  CHECK(r.signal == 0);
  CHECK(r.code == 130);
  CHECK(has(r.out, "interrupted: "));
  CHECK(resultFrames(dir.file("long.h5")) >= 2);
}
