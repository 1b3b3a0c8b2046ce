// Self-compacting concrete (issue 4, part 5.2), reduced: the particle sizes,
// laws and measurements of the shipped scenarios. The V-funnel is
// scenarios/vfunnel.yaml with a smaller batch; the L-box is one bar pitch of
// it, periodic across the box (scenarios/lbox-slice.yaml,
// lbox-2bars-slice.yaml). A stickier concrete (the paper's 1e-2 N against
// 1e-3 N) leaves the V-funnel more slowly; wider bar spacing lets more
// concrete past the bars of the L-box. The numbers are read from the
// scenarios' own measurements (vfunnel-discharge, lbox of the concrete
// plugin), sampled as vedo-sim samples them.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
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
// output: the geometry, the particles, the law and the measurements stay
// those of the file.
std::string reduced(std::string y, const std::string& fill, double binding) {
  y = std::regex_replace(y, std::regex("  - random_fill:[^\n]*\n"), "");
  y = std::regex_replace(y, std::regex("interactions:\n"), fill + "interactions:\n");
  std::ostringstream fb;
  fb << "binding_force: " << binding;
  y = std::regex_replace(y, std::regex("binding_force: 0\\.0\\d+"), fb.str());
  return std::regex_replace(y, std::regex("  output: [^\n]*\n"), "");
}

std::string fillLine(const std::string& lo, const std::string& hi, int nAgg, int nMor, int seed) {
  return "  - random_fill: {models: [{model: agg, count: " + std::to_string(nAgg) +
         "}, {model: mor, count: " + std::to_string(nMor) + "}], box: {lo: " + lo + ", hi: " + hi +
         "}, seed: " + std::to_string(seed) + "}\n";
}

struct Run {
  Assembly a;
  Simulation& sim() { return *a.simulation; }
  Measurement& measurement() {
    REQUIRE(a.measurements.size() == 1);
    return *a.measurements[0].measurement;
  }
  // Steps to `until`, sampling the measurement every `every` seconds as the
  // host does at its outputs; stops early once `done` says so.
  template <class Done> void advance(double until, double every, Done done) {
    Measurement& m = measurement();
    std::vector<double> v(m.columns().size());
    const auto n = std::uint64_t(std::llround(every / sim().dt()));
    m.sample(sim(), v.data());
    while (sim().time() < until - 0.5 * sim().dt()) {
      sim().advance(n);
      m.sample(sim(), v.data());
      if (done(v)) break;
    }
  }
  double summary(const std::string& name) {
    for (const SummaryValue& s : measurement().summary())
      if (s.name == name) return s.value;
    FAIL("no summary value " << name);
    return 0;
  }
};

void assemble(Run& r, const std::string& yaml) {
  static bool loaded = false;
  if (!loaded) {
    test::harness().loader().load("concrete", SourceLoc{"test", 0, 0});
    loaded = true;
  }
  r.a = test::harness().assemble(yaml);
}

// Time from the gate opening until half of the batch has passed the outlet
// (the vfunnel-discharge measurement's half_discharge_time).
double halfDischargeTime(double binding, int seed) {
  const std::string fill =
      fillLine("[-0.0325, -0.0375, 0.001]", "[0.0325, 0.0375, 0.149]", 25, 650, seed) +
      fillLine("[-0.0325, -0.0375, 0.151]", "[0.0325, 0.0375, 0.199]", 10, 250, seed + 100);
  Run r;
  assemble(r, reduced(scenario("vfunnel"), fill, binding));
  r.advance(0.4 + 1.0, 0.01, [](const std::vector<double>& v) { return v[2] > 0.55; });
  return r.summary("half_discharge_time");
}

// Mass fraction of the concrete past the bars (the lbox measurement's
// passed_fraction) at the end of a shipped slice scenario (1 s: 0.6 s after
// the gate opens), as the file stands but without output.
double passedFraction(const std::string& file) {
  Run r;
  assemble(r, std::regex_replace(scenario(file), std::regex("  output: [^\n]*\n"), ""));
  r.advance(1.0, 0.02, [](const std::vector<double>&) { return false; });
  return r.summary("passed_fraction");
}

} // namespace

TEST_CASE("concrete: a higher binding force slows the V-funnel discharge") {
  // The paper's two binding forces: 1e-2 N is 3.9 mortar weights, 1e-3 N
  // 0.39 (docs/concrete.md).
  const double sticky = halfDischargeTime(1e-2, 5), sandy = halfDischargeTime(1e-3, 5);
  INFO("half-discharge time: F_b = 1e-2 N " << sticky << " s, F_b = 1e-3 N " << sandy << " s");
  REQUIRE(std::isfinite(sandy));
  CHECK(sandy < 1.0);
  // Measured (capture distance 0.75 mm, the kernel that keeps contact
  // history across rebuilds): 0.159 s vs 0.143 s (x 1.11); fill seeds 6 / 7
  // of this batch x 1.10 / x 1.15; the full scenarios give x 1.12. Equal
  // binding gives x 1.00.
  CHECK((!std::isfinite(sticky) || sticky > 1.04 * sandy));
}

// The slices of scenarios/lbox-slice.yaml and lbox-2bars-slice.yaml: one
// bar pitch of the L-box, periodic in y (53 mm: a 41 mm gap; 71 mm: 59 mm),
// a 19 cm column of the cohesive concrete (F_b = 1e-2 N, 3.9 mortar weights)
// in a vertical part 50 mm deep; 2 068 and 2 756 spheres, about 23 CPU-s
// together. The 59 mm gap starts to pass 0.26-0.28 s after the opening, the
// 41 mm gap (when it passes) 0.38 s.
TEST_CASE("concrete: wider bar spacing lets more concrete through the L-box") {
  const double narrow = passedFraction("lbox-slice"), wide = passedFraction("lbox-2bars-slice");
  INFO("mass fraction past the bars 0.6 s after the opening: 41 mm gap " << narrow << ", 59 mm gap "
                                                                         << wide);
  // One flow is one sample of a chaotic process: the rounding of the kernel
  // moves these numbers. Capture distance 0.75 mm, the kernel that keeps
  // contact history across rebuilds: measured here (to 1.02 s) 0.0465 vs
  // 0.256; vedo-sim to 1.0 s, fill seeds 31 (the files) / 32 / 33: 41 mm
  // 0.046 / 0.077 / 0, 59 mm 0.250 / 0.212 / 0.215, narrow/wide at most
  // 0.37. (The old kernel, which lost the bound flag of ~0.45 % of the
  // contacts per rebuild, gave 41 mm 0 to 0.091 and 59 mm 0.169 to 0.231 at
  // 1.5 mm; with every bond kept 1.5 mm passes 0.002 through 59 mm and
  // 1.0 mm 0.11 to 0.18.) The open fraction of the width alone, 59/71 over
  // 41/53, gives x 1.07: the difference is blocking at the bars.
  CHECK(wide > 0.1);
  CHECK(narrow < 0.5 * wide);
}
