#include "LawTestKit.hpp"
#include "OneWaySpring.hpp"
#include "TwoWaySpring.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::OneWaySpring;
using vedo::laws::TwoWaySpring;

namespace {
double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}
constexpr double kK = 500.0;
} // namespace

TEST_CASE("one-way-spring: pushes when overlapping, never pulls") {
  SECTION("elastic") {
    const auto law = make<OneWaySpring>({{"k", num(kK)}});
    MiniWorld w(law, 1e-6);
    w.addSphere(Vec3(-kR + 2e-6, 0, 0), Vec3::Zero());
    w.addSphere(Vec3(kR - 2e-6, 0, 0), Vec3::Zero());
    w.finalize();
    REQUIRE(w.contacts.size() == 1);
    // Body 0 (i) is left of body 1: pushed towards -x with k * 4e-6.
    CHECK(rel(w.b.f[0].x(), -kK * 4e-6) < 1e-9);
    CHECK(rel(w.b.f[1].x(), kK * 4e-6) < 1e-9);
    CHECK(rel(w.last.elasticEnergy, 0.5 * kK * 16e-12) < 1e-9);
    CHECK(w.law.stateSize() == 0);
    CHECK_FALSE(w.law.bonded());
    // A gap handed over anyway gives nothing.
    vedo::Contact c = w.geometry(0);
    c.overlap = -1e-6;
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, nullptr, tot);
    CHECK(c.force.isZero(0));
    CHECK(tot.active == 0);
  }
  SECTION("damped: the dashpot is clamped so that separation never pulls") {
    const double zeta = 0.5;
    const auto law = make<OneWaySpring>({{"k", num(kK)}, {"damping_ratio", num(zeta)}});
    MiniWorld w(law, 1e-6);
    w.addSphere(Vec3(0, 0, kR - 1e-6), Vec3(0, 0, 0.5)); // leaving fast
    w.addFloor();
    w.finalize();
    REQUIRE(w.contacts.size() == 1);
    CHECK(w.contacts[0].force.isZero(0));
    CHECK(w.last.active == 0);
    // Approaching: spring plus full dashpot.
    w.b.v[0] = Vec3(0, 0, -0.01);
    w.computeForces();
    const double g = 2 * zeta * std::sqrt(kK * sphereMass());
    CHECK(rel(w.b.f[0].z(), kK * 1e-6 + g * 0.01) < 1e-9);
    CHECK(rel(w.last.dissipated, g * 1e-4 * w.dt) < 1e-9);
  }
}

TEST_CASE("two-way-spring: bonded spring in tension and compression") {
  const auto law = make<TwoWaySpring>({{"k", num(kK)}});
  CHECK(law.bonded());
  CHECK(std::isinf(law.maxGap()));
  MiniWorld w(law, 1e-6);
  const double gap = 1e-4; // bonded at a distance
  w.addSphere(Vec3(-kR - gap / 2, 0, 0), Vec3::Zero());
  w.addSphere(Vec3(kR + gap / 2, 0, 0), Vec3::Zero());
  w.finalize();
  REQUIRE(w.contacts.size() == 1);
  CHECK(w.b.f[0].isZero(1e-18)); // at rest where it was made
  CHECK(rel(TwoWaySpring::restDistance(w.b, w.contacts[0], w.state.data()), 2 * kR + gap) < 1e-12);

  SECTION("stretched: attracts") {
    w.b.x[1].x() += 2e-5;
    w.computeForces();
    CHECK(rel(w.b.f[0].x(), kK * 2e-5) < 1e-6);
    CHECK(rel(w.b.f[1].x(), -kK * 2e-5) < 1e-6);
    CHECK(rel(w.last.elasticEnergy, 0.5 * kK * 4e-10) < 1e-6);
  }
  SECTION("compressed: repels") {
    w.b.x[1].x() -= 3e-5;
    w.computeForces();
    CHECK(rel(w.b.f[0].x(), -kK * 3e-5) < 1e-6);
    CHECK(rel(w.last.elasticEnergy, 0.5 * kK * 9e-10) < 1e-6);
  }
  SECTION("oscillates about the rest distance, conserving energy") {
    w.b.v[0] = Vec3(-0.01, 0, 0);
    w.b.v[1] = Vec3(0.01, 0, 0);
    const double e0 = w.kinetic();
    double dmax = 0;
    for (int s = 0; s < 2000; ++s) {
      w.step();
      dmax = std::max(dmax, (w.b.x[1] - w.b.x[0]).norm() - 2 * kR - gap);
      REQUIRE(std::abs(w.kinetic() + w.last.elasticEnergy - e0) < 1e-3 * e0);
    }
    // Largest stretch: 1/2 k d^2 = 1/2 m* v^2 with v = 0.02 relative.
    CHECK(rel(dmax, 0.02 * std::sqrt(sphereMass() / 2 / kK)) < 0.01);
  }
}

TEST_CASE("two-way-spring: damping and breaking") {
  SECTION("damping acts along the normal") {
    const double zeta = 0.3;
    const auto law = make<TwoWaySpring>({{"k", num(kK)}, {"damping_ratio", num(zeta)}});
    MiniWorld w(law, 1e-6);
    w.addSphere(Vec3(-kR, 0, 0), Vec3(-0.01, 0, 0));
    w.addSphere(Vec3(kR, 0, 0), Vec3(0.01, 0, 0));
    w.finalize();
    const double g = 2 * zeta * std::sqrt(kK * sphereMass() / 2);
    CHECK(rel(w.b.f[0].x(), g * 0.02) < 1e-9); // resists separation
    CHECK(rel(w.last.dissipated, g * 4e-4 * w.dt) < 1e-9);
  }
  SECTION("breaks past max_tension and stays broken") {
    const double fmax = 1e-2;
    const auto law = make<TwoWaySpring>({{"k", num(kK)}, {"max_tension", num(fmax)}});
    MiniWorld w(law, 1e-6);
    w.addSphere(Vec3(-kR, 0, 0), Vec3::Zero());
    w.addSphere(Vec3(kR, 0, 0), Vec3::Zero());
    w.finalize();
    // Just below the strength: holds.
    w.b.x[1].x() += 0.99 * fmax / kK;
    w.computeForces();
    CHECK(rel(w.b.f[0].x(), 0.99 * fmax) < 1e-6);
    CHECK_FALSE(law.broken(w.state.data()));
    // Compression beyond the strength does not break it.
    w.b.x[1].x() -= 3 * fmax / kK;
    w.computeForces();
    CHECK_FALSE(law.broken(w.state.data()));
    // Past it: breaks, carries nothing, the stored energy counts as lost.
    w.b.x[1].x() += 3.02 * fmax / kK;
    w.dissipatedTotal = 0;
    w.computeForces();
    CHECK(law.broken(w.state.data()));
    CHECK(w.b.f[0].isZero(0));
    CHECK(w.last.active == 0);
    CHECK(w.last.elasticEnergy == 0);
    CHECK(rel(w.dissipatedTotal, 0.5 * kK * std::pow(1.01 * fmax / kK, 2)) < 1e-6);
    w.b.x[1].x() -= 2 * fmax / kK; // back in compression: still nothing
    w.computeForces();
    CHECK(w.b.f[0].isZero(0));
  }
}
