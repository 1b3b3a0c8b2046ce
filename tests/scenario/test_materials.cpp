// Materials and mixing: a glass sphere hitting a steel sphere with the
// moduli from `materials:` gives the same maximum force, overlap and contact
// time as the same impact with E* and G* worked out by hand (1e-12), and as
// the Hertz closed form (1 %); bad material input is rejected at its
// file:line:column with the allowed range.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {

constexpr double kRg = 1e-3, kRs = 2e-3, kRhoG = 2500, kRhoS = 7800;
constexpr double kEg = 6.3e10, kNuG = 0.24, kEs = 2.1e11, kNuS = 0.29, kV = 0.5;

std::string header() {
  return "vedo: 1\nplugins: [spheres, contact-laws]\n";
}
std::string materials() {
  std::ostringstream y;
  y.precision(17);
  y << "materials:\n"
    << "  glass: {youngs_modulus: " << kEg << ", poisson_ratio: " << kNuG << ", density: " << kRhoG
    << "}\n"
    << "  steel: {youngs_modulus: " << kEs << ", poisson_ratio: " << kNuS << ", density: " << kRhoS
    << "}\n"
    << "  pairs:\n    - {between: [steel, glass], restitution: 1.0, friction: 0.4}\n";
  return y.str();
}

std::string scenario(double dt, bool fromMaterials, double Es = 0, double Gs = 0) {
  std::ostringstream y;
  y.precision(17);
  y << header() << "system: {dt: " << dt << ", end_time: 1}\n";
  if (fromMaterials)
    y << materials() << "models:\n"
      << "  bead: {shape: sphere, radius: " << kRg << ", material: glass}\n"
      << "  ball: {shape: sphere, radius: " << kRs << ", material: steel}\n";
  else
    y << "models:\n"
      << "  bead: {shape: sphere, radius: " << kRg << ", density: " << kRhoG << "}\n"
      << "  ball: {shape: sphere, radius: " << kRs << ", density: " << kRhoS << "}\n";
  y << "objects:\n"
    << "  - {model: bead, position: [" << -kRg * 1.0001 << ", 0, 0], velocity: [" << kV
    << ", 0, 0]}\n"
    << "  - {model: ball, position: [" << kRs * 1.0001 << ", 0, 0]}\n"
    << "interactions:\n  - between: [bead, ball]\n    solver: hertz-mindlin\n";
  if (!fromMaterials)
    y << "    params: {effective_youngs_modulus: " << Es << ", effective_shear_modulus: " << Gs
      << ", restitution: 1.0, friction: 0.4}\n";
  return y.str();
}

struct Impact {
  double maxForce = 0, maxOverlap = 0, duration = -1;
};

Impact run(const std::string& yaml) {
  Assembly a = test::harness().assemble(yaml);
  Simulation& s = *a.simulation;
  const Index i = s.indexOf(1), j = s.indexOf(2);
  Impact out;
  double prevOverlap = -1, prevT = 0, tIn = -1;
  for (int k = 0; k < 100000 && out.duration < 0; ++k) {
    s.step();
    const double overlap = kRg + kRs - (s.bodies.x[i] - s.bodies.x[j]).norm();
    out.maxOverlap = std::max(out.maxOverlap, overlap);
    out.maxForce = std::max(out.maxForce, s.bodies.f[i].norm());
    if (tIn < 0 && overlap > 0 && prevOverlap <= 0)
      tIn = prevT + (s.time() - prevT) * (-prevOverlap) / (overlap - prevOverlap);
    if (tIn >= 0 && overlap <= 0 && prevOverlap > 0)
      out.duration = prevT + (s.time() - prevT) * prevOverlap / (prevOverlap - overlap) - tIn;
    prevOverlap = overlap;
    prevT = s.time();
  }
  return out;
}

InputError errorOf(const std::string& yaml) {
  try {
    test::harness().assemble(yaml);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for:\n" << yaml);
  throw std::logic_error("unreachable");
}

// Line and column (1-based) of the first occurrence of `what` in text.
std::pair<int, int> at(const std::string& text, const std::string& what) {
  const std::size_t p = text.find(what);
  REQUIRE(p != std::string::npos);
  int line = 1;
  std::size_t lineStart = 0;
  for (std::size_t k = 0; k < p; ++k)
    if (text[k] == '\n') ++line, lineStart = k + 1;
  return {line, int(p - lineStart) + 1};
}

void requireAt(const std::string& text, const std::string& what, const std::string& says) {
  const InputError e = errorOf(text);
  INFO(e.what());
  const auto [line, column] = at(text, what);
  CHECK(e.where().file == "test.yaml");
  CHECK(e.where().line == line);
  CHECK(e.where().column == column);
  CHECK(std::string(e.what()).find(says) != std::string::npos);
}

} // namespace

TEST_CASE("materials: glass on steel equals the hand-computed E*, G* and the Hertz closed form") {
  // By hand (Johnson 1985): 1/E* = sum (1 - nu^2)/E, 1/G* = sum (2 - nu)/G.
  const double Es = 1 / ((1 - kNuG * kNuG) / kEg + (1 - kNuS * kNuS) / kEs);
  const double Gg = kEg / (2 * (1 + kNuG)), Gst = kEs / (2 * (1 + kNuS));
  const double Gs = 1 / ((2 - kNuG) / Gg + (2 - kNuS) / Gst);
  const double mg = 4.0 / 3.0 * M_PI * std::pow(kRg, 3) * kRhoG;
  const double ms = 4.0 / 3.0 * M_PI * std::pow(kRs, 3) * kRhoS;
  const double mstar = mg * ms / (mg + ms), rstar = kRg * kRs / (kRg + kRs);
  const double dmax = std::pow(15 * mstar * kV * kV / (16 * Es * std::sqrt(rstar)), 0.4);
  const double fmax = 4.0 / 3.0 * Es * std::sqrt(rstar) * std::pow(dmax, 1.5);
  const double tHertz = 2.868265 * std::pow(mstar * mstar / (rstar * Es * Es * kV), 0.2);
  const double dt = tHertz / 4000;

  const Impact byMaterials = run(scenario(dt, true));
  const Impact byHand = run(scenario(dt, false, Es, Gs));
  INFO("F_max " << byMaterials.maxForce << " (Hertz " << fmax << "), delta_max "
                << byMaterials.maxOverlap << " (" << dmax << "), t_c " << byMaterials.duration
                << " (" << tHertz << ")");
  REQUIRE(byMaterials.duration > 0);
  CHECK(byMaterials.maxForce == Approx(byHand.maxForce).epsilon(1e-12));
  CHECK(byMaterials.maxOverlap == Approx(byHand.maxOverlap).epsilon(1e-12));
  CHECK(byMaterials.duration == Approx(byHand.duration).epsilon(1e-12));
  CHECK(byMaterials.maxForce == Approx(fmax).epsilon(0.01));
  CHECK(byMaterials.maxOverlap == Approx(dmax).epsilon(0.01));
  CHECK(byMaterials.duration == Approx(tHertz).epsilon(0.01));
}

TEST_CASE("materials: bad input names file:line:column and the allowed range") {
  const std::string good = scenario(1e-9, true);
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t p = t.find(from);
    REQUIRE(p != std::string::npos);
    return t.replace(p, from.size(), to);
  };
  SECTION("negative modulus") {
    const std::string t = replace("youngs_modulus: 63000000000", "youngs_modulus: -5");
    requireAt(t, "-5", "allowed > 0");
  }
  SECTION("Poisson's ratio outside (-1, 0.5]") {
    const std::string t = replace("poisson_ratio: 0.28999999999999998", "poisson_ratio: 0.7");
    requireAt(t, "0.7", "allowed (-1, 0.5]");
  }
  SECTION("a material named but not defined") {
    const std::string t = replace("material: steel", "material: steal");
    requireAt(t, "steal", "unknown material 'steal'");
  }
  SECTION("a pair without its mixing data") {
    const std::string t =
        replace("    - {between: [steel, glass], restitution: 1.0, friction: 0.4}\n",
                "    - {between: [glass, glass], restitution: 1.0}\n");
    requireAt(t, "[bead, ball]", "no pair entry");
  }
  SECTION("a pair value out of the law's range, at the pair's line") {
    const std::string t =
        replace("restitution: 1.0, friction: 0.4}", "restitution: 1.5, friction: 0.4}");
    requireAt(t, "1.5", "allowed");
  }
}
