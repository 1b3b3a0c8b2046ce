// The capsule-capsule detector against a brute-force search over densely
// sampled points of both axis segments, over random poses; and the cases
// with more than one nearest pair (parallel, crossing axes).
#include "CapsuleCapsuleDetector.hpp"
#include "CapsuleTestSupport.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace capsuletest;
using vedo::capsules::CapsuleCapsuleDetector;

namespace {
// Distance from p to the segment c + s a, |s| <= L, along it: within 1e-9
// of the segment's line and span.
bool onSegment(const Vec3& p, const Vec3& c, const Vec3& a, Scalar L) {
  const Scalar s = a.dot(p - c);
  return std::abs(s) <= L + 1e-9 && (p - c - s * a).norm() < 1e-9;
}
} // namespace

TEST_CASE("capsule-capsule matches the nearest pair of sampled axis points over random poses",
          "[capsules][property]") {
  const std::size_t n = 400;
  const int samples = 400;
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.05, 1.0);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = INFINITY;
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar Ri = size(rng), Li = size(rng), Rj = size(rng), Lj = size(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    // Centres close enough for the caps, the sides and deep overlaps.
    const Vec3 xi = xj + Vec3(u(rng), u(rng), u(rng)) * (Li + Lj + Ri + Rj) * 0.7;
    t.set(t.i(k), t.first, xi, randomRotation(rng), {Ri, Li});
    t.set(t.j(k), t.second, xj, randomRotation(rng), {Rj, Lj});
  }
  REQUIRE(t.run(CapsuleCapsuleDetector(), 3) == n);

  int overlapping = 0, interior = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = t.storage[k];
    const Index i = t.i(k), j = t.j(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar *rowI = t.first.row(t.bodies.shapeRow[i]),
                 *rowJ = t.second.row(t.bodies.shapeRow[j]);
    const Vec3 ai = t.bodies.q[i] * Vec3::UnitZ(), aj = t.bodies.q[j] * Vec3::UnitZ();
    INFO("pose " << k);
    REQUIRE(c.pair == 3 + k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    CHECK(c.radius == Approx(rowI[0] * rowJ[0] / (rowI[0] + rowJ[0])));

    // Brute force: the nearest of samples x samples axis points. It is at
    // most half a sample spacing on each segment above the true distance.
    Scalar brute = INFINITY;
    for (int a = 0; a < samples; ++a) {
      const Vec3 pi = xi + (-rowI[1] + 2 * rowI[1] * a / (samples - 1)) * ai;
      for (int b = 0; b < samples; ++b) {
        const Vec3 pj = xj + (-rowJ[1] + 2 * rowJ[1] * b / (samples - 1)) * aj;
        brute = std::min(brute, (pi - pj).squaredNorm());
      }
    }
    brute = std::sqrt(brute);
    const Scalar tol = (rowI[1] + rowJ[1]) / (samples - 1) + 1e-9;

    // The record's axis points: the contact point moved back along n.
    const Vec3 point = xi + c.ri;
    const Vec3 pi = point + (rowI[0] - 0.5 * c.overlap) * c.n;
    const Scalar dist = rowI[0] + rowJ[0] - c.overlap;
    const Vec3 pj = pi - dist * c.n;
    CHECK(onSegment(pi, xi, ai, rowI[1]));
    CHECK(onSegment(pj, xj, aj, rowJ[1]));
    // Points of the segments no farther apart than the sampled minimum are
    // a nearest pair (no pair can be nearer than the true minimum).
    CHECK(dist <= brute + 1e-9);
    CHECK(dist >= brute - tol);
    CHECK((xj + c.rj - point).norm() < 1e-12);
    // Nearest interior points are joined perpendicularly to both axes.
    if (std::abs(ai.dot(pi - xi)) < rowI[1] - 1e-9 && std::abs(aj.dot(pj - xj)) < rowJ[1] - 1e-9 &&
        dist > 1e-9) {
      CHECK(std::abs(c.n.dot(ai)) < 1e-9);
      CHECK(std::abs(c.n.dot(aj)) < 1e-9);
      ++interior;
    }
    overlapping += c.overlap > 0;
  }
  CHECK(overlapping > 100);
  CHECK(interior > 30);
}

TEST_CASE("capsule-capsule: parallel capsules touch at the middle of their common span",
          "[capsules]") {
  Batch t;
  t.resize(1);
  t.ctx.maxGap = 0;
  const Quat alongX(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  // Both along x, spans [-1, 1] and [0.4, 3.4], 0.3 apart in z, radii 0.2.
  t.set(t.i(0), t.first, Vec3(0, 0, 0.3), alongX, {0.2, 1.0});
  t.set(t.j(0), t.second, Vec3(1.9, 0, 0), alongX, {0.2, 1.5});
  REQUIRE(t.run(CapsuleCapsuleDetector()) == 1);
  const Contact& c = t.storage[0];
  CHECK((c.n - Vec3(0, 0, 1)).norm() < 1e-12);
  CHECK(c.overlap == Approx(0.1));
  CHECK((t.bodies.x[0] + c.ri - Vec3(0.7, 0, 0.15)).norm() < 1e-12);
  // Antiparallel, the same.
  t.second = ShapeTable();
  t.set(t.j(0), t.second, Vec3(1.9, 0, 0), alongX.conjugate(), {0.2, 1.5});
  REQUIRE(t.run(CapsuleCapsuleDetector()) == 1);
  CHECK((t.bodies.x[0] + t.storage[0].ri - Vec3(0.7, 0, 0.15)).norm() < 1e-12);
  // End to end along the same line: the nearest ends.
  t.second = ShapeTable();
  t.set(t.j(0), t.second, Vec3(2.8, 0, 0.3), alongX, {0.2, 1.5});
  REQUIRE(t.run(CapsuleCapsuleDetector()) == 1);
  CHECK((t.storage[0].n - Vec3(-1, 0, 0)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.1));
  // Crossing axes: pushed apart across both.
  t.second = ShapeTable();
  t.set(t.j(0), t.second, Vec3(0, 0, 0.3), Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())),
        {0.2, 1.5});
  REQUIRE(t.run(CapsuleCapsuleDetector()) == 1);
  CHECK(std::abs(std::abs(t.storage[0].n.z()) - 1) < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.4));
  // Far apart: nothing.
  t.second = ShapeTable();
  t.set(t.j(0), t.second, Vec3(0, 5, 0), alongX, {0.2, 1.5});
  CHECK(t.run(CapsuleCapsuleDetector()) == 0);
}
