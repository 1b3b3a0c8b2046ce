// The sphere-cylinder detector against a brute-force search over sampled
// points of the cylinder's surface, for both sides, over random poses.
#include "SphereCylinderDetector.hpp"
#include "Cylinder.hpp"
#include "WallTestSupport.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::SphereCylinderDetector;

namespace {
const int kAngles = 120, kAlong = 40, kRadii = 20;

// Points of the lateral surface (and, with caps, of the two end disks) in
// the cylinder's frame; `spacing` gets the farthest any surface point is
// from one.
std::vector<Vec3> sampleCylinder(Scalar R, Scalar L, bool caps, Scalar& spacing) {
  std::vector<Vec3> pts;
  const Scalar dphi = 2 * M_PI / kAngles;
  spacing = 0.5 * std::hypot(R * dphi, 2 * L / kAlong);
  for (int a = 0; a < kAngles; ++a)
    for (int s = 0; s <= kAlong; ++s)
      pts.emplace_back(R * std::cos(a * dphi), R * std::sin(a * dphi), -L + s * 2 * L / kAlong);
  if (!caps) return pts;
  spacing = std::max(spacing, 0.5 * std::hypot(R / kRadii, R * dphi));
  for (Scalar side : {-L, L})
    for (int s = 0; s <= kRadii; ++s)
      for (int a = 0; a < kAngles; ++a) {
        const Scalar rho = R * s / kRadii;
        pts.emplace_back(rho * std::cos(a * dphi), rho * std::sin(a * dphi), side);
      }
  return pts;
}
} // namespace

TEST_CASE("sphere-cylinder outside matches the nearest sampled surface point",
          "[walls][property]") {
  const std::size_t n = 1200;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.2, 2.0), radius(0.05, 0.5);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = INFINITY; // every pair commits, so record k is pair k
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar R = size(rng), L = size(rng), r = radius(rng);
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    localCentre[k] =
        Vec3(R + 1.5 * r, R + 1.5 * r, L + 1.5 * r).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    t.setWall(k, xj, q, {R, L, 0.0}, std::hypot(R, L));
    t.setSphere(k, xj + q * localCentre[k], r);
  }
  REQUIRE(t.run(SphereCylinderDetector()) == n);

  int inside = 0, lateral = 0, flat = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = t.storage[k];
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar r = t.bodies.radius[i];
    const Scalar* row = t.walls.row(t.bodies.shapeRow[j]);
    const Scalar R = row[0], L = row[1];
    const Vec3 lc = localCentre[k];
    INFO("pose " << k << " local centre " << lc.transpose() << " R " << R << " L " << L);
    REQUIRE(c.pair == k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));

    // The implied wall point lies on the lateral surface or on a cap...
    const Scalar dist = r - c.overlap;
    const Vec3 w = t.bodies.q[j].conjugate() * (xi - dist * c.n - xj);
    const Scalar rhoW = std::hypot(w.x(), w.y());
    const bool onSide = std::abs(rhoW - R) < 1e-9 && std::abs(w.z()) <= L + 1e-9;
    const bool onCap = std::abs(std::abs(w.z()) - L) < 1e-9 && rhoW <= R + 1e-9;
    CHECK((onSide || onCap));
    // ...and no sampled surface point is nearer.
    Scalar spacing, nearest = INFINITY;
    for (const Vec3& s : sampleCylinder(R, L, true, spacing))
      nearest = std::min(nearest, (s - lc).norm());
    CHECK(std::abs(dist) <= nearest + 1e-9);
    CHECK(std::abs(dist) >= nearest - spacing - 1e-9);
    const bool in = std::hypot(lc.x(), lc.y()) < R && std::abs(lc.z()) < L;
    CHECK((dist < 0) == in);
    inside += in;

    // Curved face: sphere on a cylinder; flat cap: sphere on a plane.
    if (onSide && std::abs(w.z()) < L - 1e-6) {
      CHECK(c.radius == Approx(r * R / (r + R)));
      ++lateral;
    } else if (onCap && rhoW < R - 1e-6) {
      CHECK(c.radius == Approx(r));
      ++flat;
    }
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
  }
  CHECK(inside > 20);
  CHECK(lateral > 100);
  CHECK(flat > 100);
}

TEST_CASE("sphere-cylinder inside a tube matches the nearest sampled wall point",
          "[walls][property]") {
  const std::size_t n = 1200;
  const Scalar maxGap = 0.05;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.5, 2.0), unit(0, 1);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = maxGap;
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar R = size(rng), L = size(rng), r = 0.4 * R * unit(rng) + 0.01;
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    // Mostly near the wall, some past the tube's ends or into the wall.
    const Scalar rho = (R - r) + r * 1.5 * u(rng) - 0.1 * R * unit(rng);
    const Scalar phi = M_PI * u(rng);
    localCentre[k] =
        Vec3(std::abs(rho) * std::cos(phi), std::abs(rho) * std::sin(phi), 1.2 * L * u(rng));
    t.setWall(k, xj, q, {R, L, 1.0}, std::hypot(R, L));
    t.setSphere(k, xj + q * localCentre[k], r);
  }
  const std::size_t count = t.run(SphereCylinderDetector());

  std::size_t next = 0, pastEnds = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar r = t.bodies.radius[i];
    const Scalar* row = t.walls.row(t.bodies.shapeRow[j]);
    const Scalar R = row[0], L = row[1];
    const Vec3 lc = localCentre[k];
    Scalar spacing, nearest = INFINITY;
    for (const Vec3& s : sampleCylinder(R, L, false, spacing))
      nearest = std::min(nearest, (s - lc).norm());
    const Scalar rho = std::hypot(lc.x(), lc.y());
    const Scalar signedNearest = rho > R ? -nearest : nearest;
    // Past the ends a sphere has left the tube: no contact at all.
    if (std::abs(lc.z()) > L) {
      ++pastEnds;
      continue;
    }
    // Far from the boundary of the cut the sampling is decisive.
    if (signedNearest - r > maxGap + spacing) continue;
    INFO("pose " << k << " local centre " << lc.transpose() << " R " << R << " L " << L);
    if (next == count || t.storage[next].pair != k) {
      // Only a pair within sampling error of the cut-off may be left out.
      CHECK(signedNearest - r > maxGap - spacing);
      continue;
    }
    const Contact& c = t.storage[next];
    ++next;
    CHECK(c.i == i);
    CHECK(c.j == j);
    const Scalar dist = r - c.overlap;
    CHECK(dist - r < maxGap);
    CHECK(std::abs(dist - signedNearest) <= spacing + 1e-9);
    CHECK(std::abs(dist) <= nearest + 1e-9);
    CHECK((dist < 0) == (rho > R));
    // The normal points from the wall towards the axis.
    const Vec3 axis = t.bodies.q[j] * Vec3::UnitZ();
    CHECK(std::abs(c.n.dot(axis)) < 1e-12);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    if (rho > 1e-9) CHECK(c.n.dot(xi - xj - axis * axis.dot(xi - xj)) < 0);
    const Vec3 w = t.bodies.q[j].conjugate() * (xi - dist * c.n - xj);
    CHECK(std::hypot(w.x(), w.y()) == Approx(R).margin(1e-9));
    CHECK(c.radius == Approx(r * R / (R - r)));
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
  }
  CHECK(next == count);
  CHECK(pastEnds > 50);
  CHECK(count > n / 10);
}

TEST_CASE("sphere-cylinder analytic cases: bar side, cap, drum", "[walls]") {
  Batch t;
  t.resize(1);
  t.ctx.maxGap = INFINITY;
  // A bar along world x (local z rotated onto x).
  const Quat q(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));
  t.setWall(0, Vec3(0, 0, 0), q, {1.0, 3.0, 0.0}, std::hypot(1.0, 3.0));
  t.setSphere(0, Vec3(0.5, 0, 1.4), 0.5);
  REQUIRE(t.run(SphereCylinderDetector()) == 1);
  CHECK((t.storage[0].n - Vec3(0, 0, 1)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.1));
  CHECK(t.storage[0].radius == Approx(0.5 / 1.5));
  t.spheres = ShapeTable();
  t.setSphere(0, Vec3(3.3, 0.2, 0.1), 0.5);
  REQUIRE(t.run(SphereCylinderDetector()) == 1);
  CHECK((t.storage[0].n - Vec3(1, 0, 0)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.2));
  CHECK(t.storage[0].radius == Approx(0.5));
  // The same cylinder as a drum: a sphere resting on the inside.
  t.walls = ShapeTable();
  t.setWall(0, Vec3(0, 0, 0), q, {1.0, 3.0, 1.0}, std::hypot(1.0, 3.0));
  t.spheres = ShapeTable();
  t.setSphere(0, Vec3(1.0, 0, -0.6), 0.5);
  REQUIRE(t.run(SphereCylinderDetector()) == 1);
  CHECK((t.storage[0].n - Vec3(0, 0, 1)).norm() < 1e-12);
  CHECK(t.storage[0].overlap == Approx(0.1));
  CHECK(t.storage[0].radius == Approx(0.5 * 1.0 / 0.5));
  CHECK((t.storage[0].ri - Vec3(0, 0, -0.45)).norm() < 1e-12);
}
