// The sphere-capsule detector against a brute-force search over the sampled
// surface of the capsule, over random poses of both bodies.
#include "SphereCapsuleDetector.hpp"
#include "CapsuleTestSupport.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace capsuletest;
using vedo::capsules::SphereCapsuleDetector;

TEST_CASE("sphere-capsule matches the nearest sampled surface point over random poses",
          "[capsules][property]") {
  const std::size_t n = 1000;
  std::mt19937_64 rng(404);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.1, 1.5), radius(0.05, 0.5);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = INFINITY; // every pair commits, so record k is pair k
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar R = size(rng), L = size(rng), r = radius(rng);
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    localCentre[k] =
        Vec3(R + 1.5 * r, R + 1.5 * r, L + R + 1.5 * r).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    t.set(t.j(k), t.second, xj, q, {R, L});
    // The sphere's own orientation must not matter.
    t.set(t.i(k), t.first, xj + q * localCentre[k], randomRotation(rng), {r});
  }
  const Index firstPair = 9;
  REQUIRE(t.run(SphereCapsuleDetector(), firstPair) == n);

  int inside = 0, side = 0, ends = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = t.storage[k];
    const Index i = t.i(k), j = t.j(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar r = t.bodies.radius[i];
    const Scalar* row = t.second.row(t.bodies.shapeRow[j]);
    const Scalar R = row[0], L = row[1];
    const Vec3 lc = localCentre[k];
    INFO("pose " << k << " local centre " << lc.transpose() << " R " << R << " L " << L);
    REQUIRE(c.pair == firstPair + k);
    CHECK(c.slot == firstPair + k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    CHECK(c.radius == Approx(r * R / (r + R)));

    // The capsule point the record implies lies on its surface, where the
    // surface's normal is the contact normal...
    const Scalar dist = r - c.overlap;
    const Vec3 w = t.bodies.q[j].conjugate() * (xi - dist * c.n - xj);
    Vec3 normal = Vec3::Zero();
    REQUIRE(onCapsuleSurface(w, R, L, normal));
    CHECK((t.bodies.q[j] * normal - c.n).norm() < 1e-9);
    // ...and no sampled surface point is nearer to the centre.
    Scalar spacing, nearest = INFINITY;
    for (const Vec3& s : sampleCapsule(R, L, spacing)) nearest = std::min(nearest, (s - lc).norm());
    CHECK(std::abs(dist) <= nearest + 1e-9);
    CHECK(std::abs(dist) >= nearest - spacing - 1e-9);
    const bool in = insideCapsule(lc, R, L);
    CHECK((dist < 0) == in);
    inside += in;
    (std::abs(w.z()) < L ? side : ends) += 1;

    // One contact point seen from both bodies, halfway into the overlap.
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
  }
  CHECK(inside > 20);
  CHECK(side > 100);
  CHECK(ends > 100);
}

TEST_CASE("sphere-capsule analytic cases, maxGap and the periodic shift", "[capsules]") {
  Batch t;
  t.resize(1);
  t.ctx.maxGap = 0;
  // A capsule along world x (local z turned onto x), radius 0.5, half length 2.
  const Quat q(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  t.set(t.j(0), t.second, Vec3(1, 0, 0), q, {0.5, 2.0});
  struct Case {
    Vec3 centre, normal;
    Scalar overlap;
  };
  const Case cases[] = {{Vec3(1.5, 0, 0.7), Vec3(0, 0, 1), 0.3}, // on the side
                        {Vec3(3.6, 0, 0), Vec3(1, 0, 0), 0.4},   // on the +x end
                        {Vec3(-2.0, 0, 0), Vec3(-1, 0, 0), 0.0}, // touching the -x end
                        {Vec3(0, 0, 1.3), Vec3(0, 0, 1), -0.3}}; // a gap
  for (const Case& cs : cases) {
    t.first = ShapeTable();
    t.set(t.i(0), t.first, cs.centre, Quat::Identity(), {0.5});
    INFO("centre " << cs.centre.transpose());
    // maxGap 0: only overlaps commit (a touch is a zero gap, not below it).
    const bool commits = cs.overlap > 0;
    REQUIRE(t.run(SphereCapsuleDetector()) == (commits ? 1u : 0u));
    if (!commits) continue;
    CHECK((t.storage[0].n - cs.normal).norm() < 1e-12);
    CHECK(t.storage[0].overlap == Approx(cs.overlap).margin(1e-12));
  }
  // The gap commits once maxGap exceeds it.
  t.first = ShapeTable();
  t.set(t.i(0), t.first, Vec3(0, 0, 1.3), Quat::Identity(), {0.5});
  t.ctx.maxGap = 0.31;
  REQUIRE(t.run(SphereCapsuleDetector()) == 1);
  CHECK(t.storage[0].overlap == Approx(-0.3));
  // A periodic image of the capsule, shifted by 10 along y.
  const std::vector<Vec3> images{Vec3::Zero(), Vec3(0, 10, 0)};
  t.ctx.images = images.data();
  t.ctx.maxGap = 0;
  t.first = ShapeTable();
  t.set(t.i(0), t.first, Vec3(1, 10, 0.9), Quat::Identity(), {0.5});
  CHECK(t.run(SphereCapsuleDetector()) == 0);
  t.pairs[0].image = 1;
  REQUIRE(t.run(SphereCapsuleDetector()) == 1);
  CHECK(t.storage[0].overlap == Approx(0.1));
  CHECK((t.storage[0].rj - Vec3(0, 0, 0.45)).norm() < 1e-12);
  // A centre on the axis is pushed out across it.
  t.ctx.images = nullptr;
  t.first = ShapeTable();
  t.set(t.i(0), t.first, Vec3(1.2, 0, 0), Quat::Identity(), {0.5});
  REQUIRE(t.run(SphereCapsuleDetector()) == 1);
  CHECK(std::abs(t.storage[0].n.x()) < 1e-12);
  CHECK(t.storage[0].n.norm() == Approx(1));
  CHECK(t.storage[0].overlap == Approx(1.0));
}
