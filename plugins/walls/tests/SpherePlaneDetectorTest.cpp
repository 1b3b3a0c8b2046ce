// The sphere-plane detector over random planes and sphere positions, against
// the signed distance computed from the plane's normal directly.
#include "SpherePlaneDetector.hpp"
#include "Plane.hpp"
#include "WallTestSupport.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::Plane;
using vedo::walls::SpherePlaneDetector;

TEST_CASE("sphere-plane matches the signed distance over random poses", "[walls][property]") {
  const std::size_t n = 2000;
  const Scalar maxGap = 0.1;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<Scalar> u(-1, 1), radius(0.05, 0.5);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = maxGap;
  for (std::size_t k = 0; k < n; ++k) {
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    const Scalar r = radius(rng);
    // Offsets along the plane don't matter; heights span behind to far away.
    const Vec3 local(5 * u(rng), 5 * u(rng), 2 * r * u(rng) + 0.5 * r);
    t.setWall(k, xj, q, {}, INFINITY);
    t.setSphere(k, xj + q * local, r);
  }
  const std::size_t count = t.run(SpherePlaneDetector(), 5);
  std::size_t next = 0, behind = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar r = t.bodies.radius[i];
    // The plane's normal from its rotation matrix's third column.
    const Vec3 normal = t.bodies.q[j].toRotationMatrix().col(2);
    const Scalar height = (xi - xj).dot(normal);
    if (!(height - r < maxGap)) continue;
    REQUIRE(next < count);
    const Contact& c = t.storage[next++];
    INFO("pose " << k);
    REQUIRE(c.pair == 5 + k);
    CHECK(c.slot == 5 + k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK((c.n - normal).norm() < 1e-12);
    CHECK(c.overlap == Approx(r - height).margin(1e-12));
    CHECK(c.radius == r);
    behind += height < 0;
    // The contact point lies halfway between the plane and the sphere's
    // deepest point.
    const Vec3 point = xi + c.ri;
    CHECK((point - (xj + c.rj)).norm() < 1e-12);
    CHECK((point - xj).dot(normal) == Approx(-0.5 * c.overlap).margin(1e-12));
  }
  CHECK(count == next);
  CHECK(behind > 50); // a centre behind the plane is still a contact
  CHECK(next < n - n / 10);
}

TEST_CASE("plane surface distance is signed and its bounds are unbounded", "[walls]") {
  Plane plane{Params()};
  BodyStore b;
  b.resize(1);
  b.x[0] = Vec3(1, 2, 3);
  b.q[0] = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX())); // normal along -y
  CHECK(plane.surfaceDistance(b, 0, nullptr, Vec3(7, 1.5, -4)) == Approx(0.5));
  CHECK(plane.surfaceDistance(b, 0, nullptr, Vec3(7, 2.5, -4)) == Approx(-0.5));
  Vec3 lo, hi;
  plane.bounds(b, 0, nullptr, lo, hi);
  CHECK(lo.y() == 2);
  CHECK(hi.y() == 2);
  CHECK(std::isinf(lo.x()));
  CHECK(lo.x() < 0);
  CHECK(std::isinf(hi.z()));
  CHECK(hi.z() > 0);
  b.q[0] = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitX()));
  plane.bounds(b, 0, nullptr, lo, hi);
  CHECK(std::isinf(lo.y()));
  CHECK(std::isinf(hi.z()));
  const MassProperties m = plane.massProperties(nullptr);
  CHECK_FALSE(m.finite);
  CHECK(std::isinf(m.boundingRadius));
  CHECK(plane.rowNames().empty());
}
