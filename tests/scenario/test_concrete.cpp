// Self-compacting concrete (issue 4, part 5.2), reduced: the shipped V-funnel
// and L-box geometries (scenarios/vfunnel.yaml, lbox*.yaml) with a few hundred
// spheres instead of thousands. A stickier concrete (higher binding force)
// leaves the V-funnel more slowly; wider bar spacing lets more concrete past
// the bars of the L-box.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

using namespace vedo;

namespace {

std::string scenario(const std::string& name) {
  std::ifstream f(std::string(VEDO_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  REQUIRE(f);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The shipped scenario with its fill replaced, its binding force set and no
// output: the geometry and the law stay those of the file.
std::string reduced(std::string y, const std::string& fill, double binding) {
  y = std::regex_replace(y, std::regex("  - random_fill:[^\n]*\n"), "");
  y = std::regex_replace(y, std::regex("interactions:\n"), fill + "interactions:\n");
  std::ostringstream fb;
  fb << "binding_force: " << binding;
  y = std::regex_replace(y, std::regex("binding_force: 0\\.0\\d+"), fb.str());
  return std::regex_replace(y, std::regex("  output: [^\n]*\n"), "");
}

Simulation& assembleOnce(Assembly& a, const std::string& yaml) {
  static bool loaded = false;
  if (!loaded) {
    test::harness().loader().load("concrete", SourceLoc{"test", 0, 0});
    loaded = true;
  }
  a = test::harness().assemble(yaml);
  return *a.simulation;
}

std::vector<Index> spheres(const Simulation& s) {
  std::vector<Index> out;
  for (Index i = 0; i < s.bodies.size(); ++i) {
    const std::string& g = s.groupNames[s.bodies.group[i]];
    if (g == "aggregate" || g == "mortar") out.push_back(i);
  }
  return out;
}

// Time after the gate opens (t = 0.4 s) until half of the concrete has passed
// the outlet plane z = 0; `limit` if it never does.
double halfDischargeTime(double binding) {
  const std::string fill =
      "  - random_fill: {models: [{model: agg, count: 30}, {model: mor, count: 170}], box: "
      "{lo: [-0.0325, -0.0375, 0.001], hi: [0.0325, 0.0375, 0.149]}, seed: 5}\n"
      "  - random_fill: {models: [{model: agg, count: 30}, {model: mor, count: 170}], box: "
      "{lo: [-0.0325, -0.0375, 0.151], hi: [0.0325, 0.0375, 0.299]}, seed: 6}\n";
  Assembly a;
  Simulation& s = assembleOnce(a, reduced(scenario("vfunnel"), fill, binding));
  const std::vector<Index> c = spheres(s);
  REQUIRE(c.size() == 400);
  double total = 0;
  for (Index i : c) total += s.bodies.mass[i];
  const double limit = 2.0;
  while (s.time() < 0.4 + limit) {
    s.step();
    double above = 0;
    for (Index i : c)
      if (s.bodies.x[i].z() > 0) above += s.bodies.mass[i];
    if (above < 0.5 * total) return s.time() - 0.4;
  }
  return limit;
}

// Mass fraction of the concrete beyond the bars (x > 0.05 m) 1.2 s after the
// gate opens, with the runnier concrete (F_b = 1e-3 N) so that a small batch
// flows at all. One granular flow is one sample of a chaotic process, so the
// test compares means over several random fills.
double passedFraction(const std::string& file, int seed) {
  const std::string fill =
      "  - random_fill: {models: [{model: agg, count: 120}, {model: mor, count: 700}], box: "
      "{lo: [-0.1, -0.1, 0.001], hi: [-0.001, 0.1, 0.2]}, seed: " +
      std::to_string(seed) + "}\n";
  Assembly a;
  Simulation& s = assembleOnce(a, reduced(scenario(file), fill, 1e-3));
  const std::vector<Index> c = spheres(s);
  REQUIRE(c.size() == 820);
  while (s.time() < 1.6) s.step();
  double total = 0, passed = 0;
  for (Index i : c) {
    total += s.bodies.mass[i];
    if (s.bodies.x[i].x() > 0.05) passed += s.bodies.mass[i];
  }
  return passed / total;
}

} // namespace

TEST_CASE("concrete: a higher binding force slows the V-funnel discharge") {
  // 0.1 N is 8 mortar weights: with these sphere sizes the paper's 1e-2 N
  // (0.85 weights) changes the discharge only slightly (docs/concrete.md).
  const double sticky = halfDischargeTime(1e-1), sandy = halfDischargeTime(1e-3);
  INFO("half-discharge time: F_b = 0.1 N " << sticky << " s, F_b = 1e-3 N " << sandy << " s");
  CHECK(sandy < 1.0);
  // Measured 0.230 s vs 0.204 s (x 1.13); equal binding gives x 1.00.
  CHECK(sticky > 1.08 * sandy);
}

TEST_CASE("concrete: wider bar spacing lets more concrete through the L-box") {
  double narrow = 0, wide = 0;
  const int seeds[] = {7, 8, 9};
  for (int seed : seeds) {
    narrow += passedFraction("lbox", seed) / 3;
    wide += passedFraction("lbox-2bars", seed) / 3;
  }
  INFO("mean mass fraction past the bars: 41 mm gaps " << narrow << ", 59 mm gaps " << wide);
  CHECK(wide > 0.02); // the concrete did flow
  CHECK(wide > 1.1 * narrow);
}
