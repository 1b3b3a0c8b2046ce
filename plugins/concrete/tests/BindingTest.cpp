// The binding force: touching objects stay together under a pull below F_b
// and separate above it; binding needs a touch; with F_b = 0 the law is the
// plain ISwSDF (restitution e).
#include "BindingSpringDashpotFriction.hpp"
#include "TwoBodyKit.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>

using namespace kit;
using vedo::concrete::BindingSpringDashpotFriction;

namespace {

constexpr double kKn = 5.0e3, kFb = 1.0e-2, kCapture = 2.0e-4;

BindingSpringDashpotFriction law(double fb, double e = 0.3) {
  return make<BindingSpringDashpotFriction>({{"kn", num(kKn)},
                                             {"restitution", num(e)},
                                             {"friction", num(0.5)},
                                             {"binding_force", num(fb)},
                                             {"capture_distance", num(kCapture)}});
}

// Two spheres along x resting at the bound equilibrium (overlap F_b / k_n),
// then pulled apart by +-P for 0.2 s. Returns the final gap.
double pullApart(double pull, TwoBodies& w) {
  w.b.x[0] = Vec3(kR - 0.5 * kFb / kKn, 0, 0);
  w.b.x[1] = Vec3(-kR + 0.5 * kFb / kKn, 0, 0);
  w.forces();
  REQUIRE(w.state[BindingSpringDashpotFriction::Bound] == 1);
  w.external[0] = Vec3(pull, 0, 0);
  w.external[1] = Vec3(-pull, 0, 0);
  w.forces();
  while (w.t < 0.2) w.step();
  return w.gap();
}

} // namespace

TEST_CASE("binding: parameters") {
  const auto l = law(kFb);
  CHECK(l.bindingForce() == kFb);
  CHECK(l.maxGap() == kCapture);
  CHECK(l.stateSize() == 4);
  CHECK(std::abs(l.tangentialStiffness() - 2.0 / 7.0 * kKn) < 1e-12);
  CHECK_THROWS_AS(make<BindingSpringDashpotFriction>(
                      {{"kn", num(kKn)}, {"restitution", num(0.5)}, {"damping_ratio", num(0.1)}}),
                  vedo::InputError);
  CHECK_THROWS_AS(
      make<BindingSpringDashpotFriction>({{"kn", num(kKn)}, {"binding_force", num(-1.0)}}),
      vedo::InputError);
}

TEST_CASE("binding: a pull below F_b holds, a pull above F_b separates") {
  const auto l = law(kFb);
  SECTION("below the pull-off force: still in contact at the new equilibrium") {
    const double ratio = GENERATE(0.0, 0.5, 0.9);
    TwoBodies w(l, 1e-6, false);
    const double gap = pullApart(ratio * kFb, w);
    INFO("P / F_b = " << ratio << ", gap " << gap);
    CHECK(w.state[BindingSpringDashpotFriction::Bound] == 1);
    // Static balance k_n delta = F_b - P (the dashpot has damped the jolt).
    CHECK(std::abs(-gap - (1 - ratio) * kFb / kKn) < 0.02 * kFb / kKn);
    CHECK(std::abs(w.b.v[0].x()) < 1e-5);
  }
  SECTION("above the pull-off force: released and moving apart") {
    const double ratio = GENERATE(1.1, 1.5);
    TwoBodies w(l, 1e-6, false);
    const double gap = pullApart(ratio * kFb, w);
    INFO("P / F_b = " << ratio << ", gap " << gap);
    CHECK(gap > 10 * kCapture);
    CHECK(!w.live);
    CHECK(w.b.v[0].x() - w.b.v[1].x() > 0);
  }
  SECTION("without binding any pull separates") {
    const auto free = law(0);
    TwoBodies w(free, 1e-6, false);
    w.b.x[0] = Vec3(kR, 0, 0);
    w.b.x[1] = Vec3(-kR, 0, 0);
    w.external[0] = Vec3(0.1 * kFb, 0, 0);
    w.external[1] = Vec3(-0.1 * kFb, 0, 0);
    w.forces();
    while (w.t < 0.2) w.step();
    CHECK(w.gap() > 10 * kCapture);
  }
}

TEST_CASE("binding: it needs a touch, and a pair that never touched feels nothing") {
  const auto l = law(kFb);
  TwoBodies w(l, 1e-6, false);
  w.b.x[0] = Vec3(kR + 0.25 * kCapture, 0, 0); // gap 0.5 d_c: inside the capture range
  w.b.x[1] = Vec3(-kR - 0.25 * kCapture, 0, 0);
  w.forces();
  REQUIRE(w.live); // the kernel reports the pair...
  for (int s = 0; s < 1000; ++s) w.step();
  CHECK(w.last.force.isZero(0)); // ...but an unbound gap carries no force
  CHECK(w.b.v[0].isZero(0));
  CHECK(w.state[BindingSpringDashpotFriction::Bound] == 0);
}

TEST_CASE("binding: on a fixed floor the same pull-off threshold holds") {
  const auto l = law(kFb);
  for (double ratio : {0.8, 1.2}) {
    TwoBodies w(l, 1e-6, true);
    w.b.x[0] = Vec3(0, 0, kR - kFb / kKn);
    w.external[0] = Vec3(0, 0, ratio * kFb);
    w.forces();
    while (w.t < 0.2) w.step();
    INFO("P / F_b = " << ratio);
    CHECK((w.gap() > 10 * kCapture) == (ratio > 1));
  }
}
