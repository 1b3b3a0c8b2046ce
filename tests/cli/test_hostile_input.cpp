// Hostile and absurd scenarios (issue 17): each is refused by `check` and by
// `run` alike, quickly, with file:line:column, what is allowed and exit 1;
// nothing is allocated from an absurd count, nothing runs "forever".
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <string>

using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

const std::string kHead = R"(vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 1.0e-5
  end_time: 1.0e-3
  output: {file: out.h5, every: 1.0e-4}
)";
const std::string kModels = R"(models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
)";
const std::string kLaws = R"(interactions:
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
)";
const std::string kObjects = R"(objects:
  - {model: bead, position: [0, 0, 0.002]}
  - {model: floor, position: [0, 0, 0]}
)";

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// "line:column" of the first `token` after `anchor` in `text`.
std::string at(const std::string& text, const std::string& token, const std::string& anchor = "") {
  const auto p = text.find(token, anchor.empty() ? 0 : text.find(anchor));
  REQUIRE(p != std::string::npos);
  const auto lineStart = text.rfind('\n', p);
  const auto line = std::count(text.begin(), text.begin() + long(p), '\n') + 1;
  const auto column = p - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
  return std::to_string(line) + ":" + std::to_string(column);
}

struct Both {
  vedo::test::ProcResult check, run;
};

// `check` and `run` on the same text: the same refusal, exit 1, no result.
Both refuse(const TempDir& dir, const std::string& text, const std::string& location,
            const std::vector<std::string>& parts) {
  const std::string f = dir.write("scenario.yaml", text);
  Both b{vedoSim({"check", f}, dir.path().string()),
         vedoSim({"run", "--quiet", f}, dir.path().string())};
  INFO("check: " << b.check.all() << "\nrun: " << b.run.all());
  CHECK(b.check.signal == 0);
  CHECK(b.check.code == 1);
  CHECK(b.run.code == 1);
  CHECK(b.check.err == b.run.err);
  CHECK(has(b.check.err, f + ":" + location + ": "));
  for (const auto& p : parts) CHECK(has(b.check.err, p));
  CHECK_FALSE(has(b.check.err, "bad_alloc"));
  return b;
}

} // namespace

// Point 6.
TEST_CASE("hostile: an end_time / dt of 9.2e18 steps is refused, with the allowed range") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("end_time: 1.0e-3"), 16, "end_time: 9.2e13");
  refuse(dir, s, at(s, "9.2e13"), {"end_time / dt = 9.2e+18 steps", "allowed: 1 to 1e+12 steps"});
}

TEST_CASE("hostile: dt longer than end_time is refused instead of running no step") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("dt: 1.0e-5"), 10, "dt: 1.0e-2");
  refuse(dir, s, at(s, "1.0e-2"), {"longer than end_time", "allowed: dt <= end_time"});
}

// Point 5.
TEST_CASE("hostile: a lattice of 1e15 bodies is refused before allocating, with the limit") {
  TempDir dir("vedo-hostile");
  const std::string s = kHead + kModels +
                        "objects:\n  - lattice: {model: bead, type: sc, origin: [0, 0, 0], "
                        "spacing: 0.002, count: [100000, 100000, 100000]}\n" +
                        kLaws;
  refuse(dir, s, at(s, "[100000"),
         {"1e+15 bodies", "GB of memory", "exceed the limit of 1e+07", "max_bodies"});
}

TEST_CASE("hostile: random_fill counts are bounded by system.max_bodies, which raises it") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels +
                  "objects:\n  - random_fill: {model: bead, count: 50, box: {lo: [0, 0, 0], "
                  "hi: [0.1, 0.1, 0.1]}}\n" +
                  kLaws;
  std::string limited = s;
  limited.replace(limited.find("  output:"), 0, "  max_bodies: 20\n");
  refuse(dir, limited, at(limited, "{model: bead, count: 50"),
         {"50 bodies", "exceed the limit of 20 bodies"});
  const std::string f = dir.write("ok.yaml", s);
  CHECK(vedoSim({"check", f}, dir.path().string()).code == 0);
}

TEST_CASE("hostile: a body file of /dev/zero fails at once, naming the file") {
  TempDir dir("vedo-hostile");
  const std::string s =
      kHead + kModels + "objects:\n  - file: {path: /dev/zero, model: bead}\n" + kLaws;
  refuse(dir, s, at(s, "/dev/zero"), {"body file '/dev/zero' is not a regular file"});
}

TEST_CASE("hostile: a body-file line longer than 4096 characters is refused at its line") {
  TempDir dir("vedo-hostile");
  dir.write("bodies.txt", "0 0 0.01\n" + std::string(10000, '0') + "\n");
  const std::string s =
      kHead + kModels + "objects:\n  - file: {path: bodies.txt, model: bead}\n" + kLaws;
  const std::string f = dir.write("scenario.yaml", s);
  const auto r = vedoSim({"check", f}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, dir.file("bodies.txt") + ":2:1: line longer than 4096 characters"));
}

TEST_CASE("hostile: a scenario that is a device is refused") {
  TempDir dir("vedo-hostile");
  const auto r = vedoSim({"check", "/dev/zero"}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, "/dev/zero: the scenario is not a regular file"));
}

// Point 9: `check` ran fewer checks than `run`.
TEST_CASE("hostile: check refuses body ids >= 1e8 as run does") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("{model: bead, position"), 1, "{id: 200000000, ");
  refuse(dir, s, at(s, "{id: 200000000"), {"body ids must be below 1e8"});
}

TEST_CASE("hostile: check refuses a periodic cell shorter than three search cells") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("  output:"), 0,
            "  periodic: {axes: [x], lo: [-0.003, 0, 0], hi: [0.003, 0, 0]}\n");
  refuse(dir, s, at(s, "{axes: [x]"), {"periodic cell along axis x", "shorter than three"});
}

TEST_CASE("hostile: a shape's own error is located at its parameter") {
  TempDir dir("vedo-hostile");
  // The range of hole_radius is > 0; the shape itself refuses a hole wider
  // than the plate, and the message points at the value.
  const std::string s = kHead + kModels +
                        "  lid: {shape: plate-with-hole, half_length_x: 0.1, half_length_y: 0.1, "
                        "thickness: 0.01, hole_radius: 0.2, behavior: fixed, density: 0, "
                        "group: walls}\n" +
                        kObjects + kLaws;
  refuse(dir, s, at(s, "0.2,"), {"plate-with-hole: hole_radius 0.2 m must be below"});
}

// Point 10.
TEST_CASE("hostile: a radius of 1e308 (mass inf) is refused") {
  TempDir dir("vedo-hostile");
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("radius: 1.0e-3"), 14, "radius: 1e308");
  refuse(dir, s, at(s, "bead:"), {"its mass", "not finite numbers", "allowed"});
}

TEST_CASE("hostile: youngs_modulus .inf is refused as -.inf is, with the range") {
  TempDir dir("vedo-hostile");
  for (const std::string v : {".inf", "-.inf"}) {
    INFO(v);
    std::string s = kHead + kModels + kObjects + kLaws;
    s.replace(s.find("5.0e6"), 5, v);
    refuse(dir, s, at(s, v, "params:"),
           {"'youngs_modulus'", "must be a finite number; allowed > 0 Pa"});
  }
}

// Point 7, through the reader.
TEST_CASE("hostile: a random_fill box of +-1e19 m is refused with a message") {
  TempDir dir("vedo-hostile");
  const std::string s = kHead + kModels +
                        "objects:\n  - random_fill: {model: bead, count: 5, box: {lo: [-1e19, "
                        "-1e19, -1e19], hi: [1e19, 1e19, 1e19]}}\n" +
                        kLaws;
  refuse(dir, s, at(s, "{model: bead, count: 5,"),
         {"more than 2^40 bodies", "allowed: a finite region"});
}

// Point 11: 80 000 keys took 22 s to reach the first error (quadratic
// duplicate search); hashed, 200 000 are read in well under a second. The
// test checks the result, not the time (no wall-clock assertions).
TEST_CASE("hostile: a duplicate key after 200 000 keys is found and located") {
  TempDir dir("vedo-hostile");
  std::string params = "    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: "
                       "0.5, friction: 0.5";
  for (int k = 0; k < 200000; ++k) params += ", k" + std::to_string(k) + ": 1";
  params += ", k7: 2}\n";
  std::string s = kHead + kModels + kObjects + kLaws;
  s.replace(s.find("    params:"), std::string::npos, params);
  const std::string f = dir.write("scenario.yaml", s);
  const auto r = vedoSim({"check", f}, dir.path().string());
  CHECK(r.code == 1);
  CHECK(has(r.err, f + ":" + at(s, "k7: 2") + ": "));
  CHECK(has(r.err, "duplicate key 'k7' (first given at " + f + ":" + at(s, "k7: 1") + ")"));
}

// Point 12: a fuzzed vertex of -2147483649 among millimetres kept the sieve
// search looping for minutes.
TEST_CASE("hostile: a polyhedron with a mistyped vertex is refused at once") {
  TempDir dir("vedo-hostile");
  const std::string s =
      "vedo: 1\nplugins: [walls, polyhedra]\nsystem: {dt: 1.0e-5, end_time: 1.0e-3}\n"
      "models:\n  agg: {shape: polyhedron, generator: vertices, size: 0.01, size_by: sieve, "
      "density: 2650, group: a,\n    vertices: \"0.41 0.33 0.01; -0.31 -0.40 0.09; 0.22 0.10 "
      "0.30; -0.42 0.36 0.003; 0.05 -2147483649 0.015\"}\n"
      "objects:\n  - {model: agg, position: [0, 0, 0.02]}\n";
  refuse(dir, s, at(s, "\"0.41"),
         {"polyhedron: the vertices' hull is", "longest / shortest extent"});
}
