// The sphere-sphere detector over random batches, against a direct
// computation of each pair's geometry.
#include "SphereSphereDetector.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace vedo;
using vedo::spheres::SphereSphereDetector;

namespace {
struct Batch {
  BodyStore bodies;
  ShapeTable table;
  std::vector<Vec3> images;
  std::vector<PairRef> pairs;
  std::vector<Contact> storage;
  InteractionContext ctx;
};

// n pairs of random spheres; pair k is bodies (2k, 2k+1), sometimes shifted
// by a periodic image, at distances around contact.
void makeBatch(Batch& t, std::size_t n, std::uint64_t seed, Scalar maxGap) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Scalar> u(-1, 1), radius(0.01, 0.5);
  t.images = {Vec3::Zero(), Vec3(3, 0, 0), Vec3(0, -4, 0), Vec3(1, 2, -3)};
  t.bodies.resize(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = Index(2 * k), j = Index(2 * k + 1);
    t.bodies.radius[i] = radius(rng);
    t.bodies.radius[j] = radius(rng);
    t.bodies.shapeRow[i] = t.table.addRow({t.bodies.radius[i]});
    t.bodies.shapeRow[j] = t.table.addRow({t.bodies.radius[j]});
    const std::uint32_t image = std::uint32_t(rng() % t.images.size());
    Vec3 dir(u(rng), u(rng), u(rng));
    dir.normalize();
    const Scalar sum = t.bodies.radius[i] + t.bodies.radius[j];
    const Scalar dist = sum * (0.5 + std::abs(u(rng))) + maxGap * u(rng);
    t.bodies.x[j] = Vec3(u(rng), u(rng), u(rng)) * 10;
    t.bodies.x[i] = t.bodies.x[j] + t.images[image] + dist * dir;
    t.pairs.push_back({i, j, image});
  }
  t.storage.resize(n);
  t.ctx.bodies = &t.bodies;
  t.ctx.shapeA = t.ctx.shapeB = &t.table;
  t.ctx.images = t.images.data();
  t.ctx.maxGap = maxGap;
}
} // namespace

TEST_CASE("sphere-sphere contacts match direct geometry over random pairs", "[spheres][property]") {
  const Scalar maxGap = 0.05;
  const std::size_t n = 5000;
  const Index firstPair = 1234;
  Batch t;
  makeBatch(t, n, 42, maxGap);
  ContactBuffer out(t.storage.data(), t.storage.size());
  SphereSphereDetector().detect(t.ctx, t.pairs.data(), firstPair, n, out);

  std::size_t next = 0, expectedCount = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = t.pairs[k];
    const Vec3 xi = t.bodies.x[p.i], xj = t.bodies.x[p.j] + t.images[p.image];
    const Scalar ri = t.bodies.radius[p.i], rj = t.bodies.radius[p.j];
    const Scalar gap = (xi - xj).norm() - ri - rj;
    if (!(gap < maxGap)) continue;
    ++expectedCount;
    REQUIRE(next < out.size());
    const Contact& c = out.data()[next++];
    INFO("pair " << k);
    REQUIRE(c.pair == firstPair + k);
    CHECK(c.slot == firstPair + k);
    CHECK(c.i == p.i);
    CHECK(c.j == p.j);
    CHECK(c.overlap == Approx(-gap).margin(1e-12));
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    CHECK((c.n - (xi - xj).normalized()).norm() < 1e-12);
    CHECK(c.radius == Approx(1 / (1 / ri + 1 / rj)));
    // Both branch vectors reach the same point, halfway into the overlap.
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    const Vec3 surfaceI = xi - ri * c.n, surfaceJ = xj + rj * c.n;
    CHECK((xi + c.ri - 0.5 * (surfaceI + surfaceJ)).norm() < 1e-12);
  }
  CHECK(out.size() == expectedCount);
  // The batch straddles the cut-off, so both outcomes must occur.
  CHECK(expectedCount > n / 10);
  CHECK(expectedCount < n - n / 10);
}

TEST_CASE("sphere-sphere without periodic images treats image 0 as no shift", "[spheres]") {
  Batch t;
  makeBatch(t, 1, 3, 0.0);
  t.bodies.radius[0] = 1.0;
  t.bodies.radius[1] = 0.5;
  t.bodies.x[0] = Vec3(0, 0, 0);
  t.bodies.x[1] = Vec3(0, 1.4, 0);
  t.pairs[0].image = 0;
  t.ctx.images = nullptr;
  ContactBuffer out(t.storage.data(), t.storage.size());
  SphereSphereDetector().detect(t.ctx, t.pairs.data(), 0, 1, out);
  REQUIRE(out.size() == 1);
  const Contact& c = out.data()[0];
  CHECK(c.overlap == Approx(0.1));
  CHECK((c.n - Vec3(0, -1, 0)).norm() < 1e-15);
  CHECK((c.ri - Vec3(0, 0.95, 0)).norm() < 1e-12);
  CHECK((c.rj - Vec3(0, -0.45, 0)).norm() < 1e-12);
  CHECK(c.radius == Approx(1.0 / 3.0));
}

TEST_CASE("sphere-sphere commits only gaps below maxGap", "[spheres]") {
  Batch t;
  makeBatch(t, 1, 5, 0.0);
  t.bodies.radius[0] = t.bodies.radius[1] = 1.0;
  t.ctx.images = nullptr;
  t.pairs[0].image = 0;
  t.bodies.x[0] = Vec3::Zero();
  t.bodies.x[1] = Vec3(2.1, 0, 0); // gap 0.1
  for (Scalar maxGap : {0.0, 0.05, 0.099, 0.101, 1.0}) {
    t.ctx.maxGap = maxGap;
    ContactBuffer out(t.storage.data(), t.storage.size());
    SphereSphereDetector().detect(t.ctx, t.pairs.data(), 0, 1, out);
    INFO("maxGap " << maxGap);
    CHECK(out.size() == (maxGap > 0.1 ? 1u : 0u));
  }
}

TEST_CASE("sphere-sphere with coincident centres gives a unit normal", "[spheres]") {
  Batch t;
  makeBatch(t, 1, 9, 0.0);
  t.ctx.images = nullptr;
  t.pairs[0].image = 0;
  t.bodies.x[1] = t.bodies.x[0];
  ContactBuffer out(t.storage.data(), t.storage.size());
  SphereSphereDetector().detect(t.ctx, t.pairs.data(), 0, 1, out);
  REQUIRE(out.size() == 1);
  CHECK(out.data()[0].n.norm() == Approx(1));
  CHECK(out.data()[0].overlap == Approx(t.bodies.radius[0] + t.bodies.radius[1]));
  CHECK(out.data()[0].ri.allFinite());
}
