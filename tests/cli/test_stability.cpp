// `vedo-sim check` estimates the critical time step from the laws (Rayleigh
// time, contact time at the largest expected impact speed) and the peak
// overlap; `run` says which one a blow-up exceeded.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <string>

using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

// A bead at v m/s towards a floor: expected impact speed 2 v.
std::string scenario(const std::string& dt, const std::string& E, const std::string& v = "1") {
  return "vedo: 1\nplugins: [spheres, walls, contact-laws]\nsystem:\n  dt: " + dt +
         "\n  end_time: 0.5\n  output: {file: out.h5, every: 0.1}\nmodels:\n"
         "  bead: {shape: sphere, radius: 1.0e-3, density: 2500, group: beads}\n"
         "  floor: {shape: plane, behavior: fixed, group: walls}\n"
         "objects:\n  - {model: bead, position: [0, 0, 0.0011], velocity: [0, 0, -" +
         v +
         "]}\n"
         "  - {model: floor, position: [0, 0, 0]}\n"
         "interactions:\n  - between: [beads, walls]\n    solver: hertz-mindlin\n"
         "    params: {youngs_modulus: " +
         E + ", poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}\n";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

} // namespace

TEST_CASE("check: a step within the estimates gets no warning, and the estimates are printed") {
  TempDir dir("vedo-cli");
  // t_H at 2 m/s = 2.868 (m*^2 / (R* E*^2 v))^(1/5) = 2.342e-4 s; T_R = 1.224e-4 s.
  const auto r =
      vedoSim({"check", dir.write("s.yaml", scenario("1.0e-6", "5.0e6"))}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 0);
  CHECK(has(r.out, "Rayleigh time 0.0001224 s"));
  CHECK(has(r.out, "Hertz contact time at 2 m/s 0.0002342 s"));
  CHECK(!has(r.out, "warning"));
}

TEST_CASE("check: a step above 1/20 of the Hertz contact time is warned about") {
  TempDir dir("vedo-cli");
  const auto r =
      vedoSim({"check", dir.write("s.yaml", scenario("1.0e-4", "5.0e6"))}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 0);
  CHECK(has(r.out, "warning: dt = 0.0001 s is above 0.05 x the Hertz contact time at 2 m/s"));
  CHECK(has(r.out, "warning: dt = 0.0001 s is above 0.2 x the Rayleigh time"));
}

TEST_CASE("run: a law too soft for the speed blows up and is named as the cause") {
  // The case: E = 5 Pa, dt = 2e-2 s, here at 0.01 m/s (2e-4 m a
  // step). The Hertz peak overlap at 2 x 0.01 m/s is ~1e-3 m, one radius:
  // too soft whatever the step.
  TempDir dir("vedo-cli");
  const std::string f = dir.write("s.yaml", scenario("2.0e-2", "5", "0.01"));
  const auto c = vedoSim({"check", f}, dir.path().string());
  INFO(c.all());
  CHECK(has(c.out, "the law is too soft for these speeds"));
  const auto r = vedoSim({"run", "--quiet", f}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 3);
  CHECK(has(r.err, "simulation stopped"));
  CHECK(has(r.err, "the law is too soft for these speeds"));
}
