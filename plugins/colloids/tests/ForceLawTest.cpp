// The closed-form surface forces, the Debye length, the JKR relations and the
// pieced-together dlvo-jkr law (continuity, pull-off, influence range).
#include "ColloidTestKit.hpp"
#include "DlvoJkr.hpp"
#include "DlvoMath.hpp"
#include "Jkr.hpp"
#include "Physics.hpp"
#include "Registration.hpp"

#include <catch2/catch.hpp>

using namespace vedo::colloids;

namespace {
// Central difference with Richardson extrapolation: error O(step^4).
template <class F> double derivative(F f, double x, double step) {
  const double d1 = (f(x + step) - f(x - step)) / (2 * step);
  const double d2 = (f(x + 2 * step) - f(x - 2 * step)) / (4 * step);
  return (4 * d1 - d2) / 3;
}
} // namespace

TEST_CASE("van der Waals force is -dU/dr of Hamaker's exact sphere-sphere energy", "[dlvo]") {
  const double A = 3.67e-20;
  // (Plain variables, not a structured binding: clang 14 cannot capture one in a lambda.)
  for (const auto& radii : {std::pair{0.275e-6, 0.175e-6}, std::pair{0.225e-6, 0.225e-6}}) {
    const double R1 = radii.first, R2 = radii.second;
    for (double h : {4e-9, 1e-8, 5e-8, 2e-7, 1e-6}) {
      const double num =
          -derivative([&](double g) { return dlvo::vdwEnergy(g, R1, R2, A); }, h, 1e-3 * h);
      INFO("R1 " << R1 << " R2 " << R2 << " h " << h);
      CHECK(dlvo::vdwForce(h, R1, R2, A) == Approx(num).epsilon(1e-6));
    }
  }
  // Near contact it is Derjaguin's -A R*/(6 h^2) (a check on the expression itself).
  const double R1 = 0.275e-6, R2 = 0.175e-6, Rs = R1 * R2 / (R1 + R2), h = 1e-10;
  CHECK(dlvo::vdwForce(h, R1, R2, A) == Approx(-A * Rs / (6 * h * h)).epsilon(2e-3));
}

TEST_CASE("double-layer force matches its closed form and -dU/dh", "[dlvo]") {
  const double eps = kEpsilon0 * 78.5, kappa = 1 / 9.6e-9, Rs = 0.1e-6;
  for (double h : {1e-9, 4e-9, 2e-8, 6e-8}) {
    const double psi = 0.056;
    const double E = std::exp(-kappa * h);
    // Equal potentials: 4 pi eps kappa R* psi^2 E/(1+E) (HHF with psi1 = psi2).
    const double closed = 4 * kPi * eps * kappa * Rs * psi * psi * E / (1 + E);
    CHECK(dlvo::edlForce(h, Rs, psi, psi, kappa, eps) == Approx(closed).epsilon(1e-12));
    for (const auto& psis :
         {std::pair{0.056, 0.056}, std::pair{0.034, 0.004}, std::pair{0.05, -0.02}}) {
      const double p1 = psis.first, p2 = psis.second;
      const double num = -derivative(
          [&](double g) { return dlvo::edlEnergy(g, Rs, p1, p2, kappa, eps); }, h, 1e-3 * h);
      INFO("h " << h << " psi " << p1 << ", " << p2);
      CHECK(dlvo::edlForce(h, Rs, p1, p2, kappa, eps) == Approx(num).epsilon(1e-6));
    }
  }
}

TEST_CASE("equal-potential double layer: the solver's one-log form equals the HHF form", "[dlvo]") {
  const double kappa = 1 / 9.6e-9, eps = 78.5 * 8.8541878128e-12, Rs = 1e-7;
  for (double psi : {0.056, 0.004})
    for (double h : {4e-9, 1e-8, 3e-8, 6e-8}) {
      double f = 0, u = 0;
      dlvo::edlEqual(h, Rs, psi, kappa, eps, f, u);
      CHECK(f == Approx(dlvo::edlForce(h, Rs, psi, psi, kappa, eps)).epsilon(1e-12));
      CHECK(u == Approx(dlvo::edlEnergy(h, Rs, psi, psi, kappa, eps)).epsilon(1e-10));
    }
}

TEST_CASE("Debye length of a 1:1 electrolyte", "[dlvo]") {
  // 1 mM at 298.15 K in water (epsr 78.5): 9.62 nm, the textbook 0.304 nm/sqrt(I).
  CHECK(dlvo::debyeLength(1e-3, 298.15, 78.5) == Approx(9.62e-9).epsilon(2e-3));
  CHECK(dlvo::debyeLength(1e-3, 298.15, 78.5) == Approx(0.304e-9 / std::sqrt(1e-3)).epsilon(3e-3));
  CHECK(dlvo::debyeLength(1e-1, 298.15, 78.5) ==
        Approx(dlvo::debyeLength(1e-3, 298.15, 78.5) / 10).epsilon(1e-12));
  const DlvoJkr law = coltest::make<DlvoJkr>(coltest::alumina(0.056));
  CHECK(law.debyeLength() == Approx(dlvo::debyeLength(1e-3, 298.15, 78.5)));
}

TEST_CASE("JKR: zero-overlap radius, neck and pull-off force 3/2 pi W R*", "[jkr]") {
  const double Es = 380e9 / (2 * (1 - 0.22 * 0.22)), W = 0.036, Rs = 0.1e-6;
  const Jkr j(Es, W, Rs);
  CHECK(std::abs(j.overlap(j.a0())) < 1e-12 * j.a0());
  CHECK(j.force(j.a0()) == Approx(-4.0 / 3.0 * kPi * W * Rs).epsilon(1e-10));
  CHECK(j.force(j.aMin()) == Approx(-5.0 / 6.0 * kPi * W * Rs).epsilon(1e-10));
  for (double d : {j.minOverlap() * 0.5, 0.0, 1e-10, 1e-9})
    CHECK(j.overlap(j.contactRadius(d)) == Approx(d).margin(1e-14 * Rs));
  // Energy is a potential of the force: dU/d delta = F.
  const double a = 1.3 * j.a0();
  const double dU = derivative([&](double x) { return j.energy(x); }, a, 1e-4 * a);
  const double dd = derivative([&](double x) { return j.overlap(x); }, a, 1e-4 * a);
  CHECK(dU / dd == Approx(j.force(a)).epsilon(1e-6));
}

TEST_CASE("JKR contact radius: a warm start (the solver's previous radius) finds the same root",
          "[jkr]") {
  const Jkr jkr(380e9 / (2 * (1 - 0.22 * 0.22)), 0.036, 1e-7);
  for (double delta : {0.9 * jkr.minOverlap(), 0.0, 1e-10, 1e-9})
    for (double guess : {jkr.aMin() * 1.01, jkr.a0(), 3 * jkr.a0()}) {
      const double a = jkr.contactRadius(delta);
      CHECK(jkr.overlap(a) == Approx(delta).margin(1e-12 * jkr.a0()));
      CHECK(jkr.contactRadius(delta, guess) == Approx(a).epsilon(1e-12));
    }
}

TEST_CASE("dlvo-jkr pull-off: pulling a contact apart needs 3/2 pi W R* within 1 %", "[jkr]") {
  const DlvoJkr law = coltest::make<DlvoJkr>(coltest::alumina(0.056));
  const double R1 = 0.275e-6, R2 = 0.175e-6, Rs = R1 * R2 / (R1 + R2);
  double flag = 0;
  law.evaluate(1e-10, R1, R2, flag); // make contact
  REQUIRE(flag == 1);
  // Displacement-controlled retraction, recording the most tensile force.
  double fmin = 0, delta = 1e-10;
  while (flag == 1) {
    fmin = std::min(fmin, law.evaluate(delta, R1, R2, flag).force);
    delta -= 1e-14;
  }
  CHECK(-fmin == Approx(1.5 * kPi * 0.036 * Rs).epsilon(0.01));
  // After the neck broke, the gap is in the bridge and attractive.
  CHECK(law.evaluate(delta, R1, R2, flag).force < 0);
}

TEST_CASE("dlvo-jkr is continuous at the cut-off gap and the range, zero beyond", "[dlvo]") {
  for (double zeta : {0.056, 0.004}) {
    const DlvoJkr law = coltest::make<DlvoJkr>(coltest::alumina(zeta));
    const double R1 = 0.225e-6, R2 = 0.175e-6, hc = 4e-9, range = 60e-9;
    double f = 0;
    auto at = [&](double h) { return law.evaluate(-h, R1, R2, f).force; };
    const double scale = std::abs(law.dlvoForce(hc, R1, R2));
    CHECK(at(hc * (1 + 1e-9)) == Approx(at(hc * (1 - 1e-9))).margin(1e-6 * scale));
    CHECK(std::abs(at(range * (1 - 1e-9))) < 1e-6 * scale);
    CHECK(at(range * 1.01) == 0);
    // Between: the DLVO force shifted by its value at the range.
    const double h = 2e-8;
    CHECK(at(h) == Approx(law.dlvoForce(h, R1, R2) - law.dlvoForce(range, R1, R2)));
    // Approach into contact: the bridge ends at the JKR force at first touch.
    const double Rs = R1 * R2 / (R1 + R2);
    CHECK(at(1e-15) == Approx(-4.0 / 3.0 * kPi * 0.036 * Rs).epsilon(1e-6));
    f = 0;
    CHECK(law.evaluate(0, R1, R2, f).force == Approx(-4.0 / 3.0 * kPi * 0.036 * Rs).epsilon(1e-6));
    CHECK(law.maxGap() == range);
  }
  // The paper's Fig. 20: 56 mV repulsive at the cut-off gap, 4 mV attractive.
  const double R = 0.225e-6;
  CHECK(coltest::make<DlvoJkr>(coltest::alumina(0.056)).dlvoForce(4e-9, R, R) > 0);
  CHECK(coltest::make<DlvoJkr>(coltest::alumina(0.034)).dlvoForce(4e-9, R, R) > 0);
  CHECK(coltest::make<DlvoJkr>(coltest::alumina(0.004)).dlvoForce(4e-9, R, R) < 0);
}

TEST_CASE("dlvo-jkr energy is a potential of its force away from the hysteresis", "[dlvo]") {
  const DlvoJkr law = coltest::make<DlvoJkr>(coltest::alumina(0.052));
  const double R1 = 0.275e-6, R2 = 0.225e-6;
  for (double delta : {-3e-8, -1e-8, -2e-9, 5e-10}) {
    auto U = [&](double d) {
      double f = delta > 0 ? 1 : 0;
      return law.evaluate(d, R1, R2, f).energy;
    };
    double f = delta > 0 ? 1 : 0;
    const double F = law.evaluate(delta, R1, R2, f).force;
    CHECK(derivative(U, delta, 1e-3 * std::abs(delta)) == Approx(F).epsilon(1e-5));
  }
}

TEST_CASE("colloids registers langevin, brownian and dlvo-jkr, and no detector", "[colloids]") {
  vedo::Registry reg;
  vedo::Registrar r(reg, "colloids");
  registerAll(r);
  CHECK(reg.motions.find("langevin") != nullptr);
  CHECK(reg.motions.find("brownian") != nullptr);
  CHECK(reg.solvers.find("dlvo-jkr") != nullptr);
  CHECK(reg.detectors.all().empty());
}
