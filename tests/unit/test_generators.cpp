#include "vedo/Error.hpp"
#include "vedo/Generators.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;

TEST_CASE("lattices have the right count and nearest-neighbour distance") {
  for (auto type : {LatticeType::SimpleCubic, LatticeType::FCC, LatticeType::HCP}) {
    const auto sites = latticeSites(type, Vec3::Zero(), 0.3, {4, 4, 4});
    const std::size_t expect = type == LatticeType::FCC ? 256 : 64;
    REQUIRE(sites.size() == expect);
    double dmin = 1e9;
    for (std::size_t a = 0; a < sites.size(); ++a)
      for (std::size_t b = a + 1; b < sites.size(); ++b)
        dmin = std::min(dmin, (sites[a] - sites[b]).norm());
    CHECK(dmin == Approx(0.3).epsilon(1e-12));
  }
}

TEST_CASE("random fill is deterministic and overlap-free") {
  std::vector<Scalar> radii(300, 0.01);
  for (std::size_t k = 0; k < 100; ++k) radii[k] = 0.02;
  const Vec3 lo(0, 0, 0), hi(0.5, 0.5, 0.5);
  const auto a = randomFill(lo, hi, radii, 42, 0.001);
  const auto b = randomFill(lo, hi, radii, 42, 0.001);
  REQUIRE(a.size() == radii.size());
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k] == b[k]);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      CHECK(a[i][d] >= lo[d] + radii[i]);
      CHECK(a[i][d] <= hi[d] - radii[i]);
    }
    for (std::size_t j = i + 1; j < a.size(); ++j)
      CHECK((a[i] - a[j]).norm() >= radii[i] + radii[j] + 0.001 - 1e-12);
  }
  const auto c = randomFill(lo, hi, radii, 43, 0.001);
  CHECK(c[0] != a[0]);
  // A box that cannot hold them is an error, not an endless loop.
  CHECK_THROWS(randomFill(lo, Vec3(0.05, 0.05, 0.05), radii, 1, 0));
}

TEST_CASE("a flat axis gives a 2D fill") {
  std::vector<Scalar> radii(50, 0.01);
  const auto p = randomFill(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), radii, 7, 0);
  for (const auto& x : p) CHECK(x.z() == 0);
}

namespace {

// Clearance of a sphere centre from the side of a frustum, computed in the
// (distance from the axis, height) half plane as a point-to-segment distance.
double sideClearance(const Frustum& f, const Vec3& p) {
  const Vec3 a = f.axis.normalized();
  const double z = (p - f.base).dot(a);
  const double rho = ((p - f.base) - z * a).norm();
  const Eigen::Vector2d q(rho, z), s0(f.radiusBase, 0), s1(f.radiusTop, f.height);
  const Eigen::Vector2d d = s1 - s0;
  const double t = std::clamp((q - s0).dot(d) / d.squaredNorm(), 0.0, 1.0);
  const double dist = (q - (s0 + t * d)).norm();
  // Inside when the point is on the axis side of the side line.
  const double cross = d.x() * (q.y() - s0.y()) - d.y() * (q.x() - s0.x());
  return cross > 0 ? dist : -dist;
}

void checkFrustumFill(const Frustum& f, const std::vector<Scalar>& radii, double gap) {
  const auto a = randomFillFrustum(f, radii, 11, gap);
  const auto b = randomFillFrustum(f, radii, 11, gap);
  REQUIRE(a.size() == radii.size());
  const Vec3 axis = f.axis.normalized();
  int bad = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == b[i]);
    const double z = (a[i] - f.base).dot(axis);
    if (z < radii[i] - 1e-12 || z > f.height - radii[i] + 1e-12) ++bad;
    if (sideClearance(f, a[i]) < radii[i] - 1e-12) ++bad;
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if ((a[i] - a[j]).norm() < radii[i] + radii[j] + gap - 1e-12) ++bad;
  }
  CHECK(bad == 0);
}

} // namespace

TEST_CASE("random fill of a cylinder: count, inside, no overlaps, deterministic") {
  std::vector<Scalar> radii(800, 0.004);
  for (std::size_t k = 0; k < 100; ++k) radii[k] = 0.007;
  Frustum cyl;
  cyl.base = Vec3(0.1, -0.2, 0.3);
  cyl.axis = Vec3(1, 1, 0.5); // not along a coordinate axis
  cyl.radiusBase = cyl.radiusTop = 0.05;
  cyl.height = 0.2;
  checkFrustumFill(cyl, radii, 0.0005);
  // Solid fraction 0.21: dense enough that the region's walls matter.
  double vol = 0;
  for (double r : radii) vol += 4.0 / 3.0 * M_PI * r * r * r;
  CHECK(vol / (M_PI * 0.05 * 0.05 * 0.2) > 0.2);
}

TEST_CASE("random fill of a cone: count, inside, no overlaps, deterministic") {
  std::vector<Scalar> radii(300, 0.005);
  Frustum funnel; // wide at the top, like a hopper
  funnel.axis = Vec3(0, 0, 1);
  funnel.radiusBase = 0.02;
  funnel.radiusTop = 0.08;
  funnel.height = 0.15;
  checkFrustumFill(funnel, radii, 0);
  Frustum pointed; // a full cone, apex at the top
  pointed.axis = Vec3(0, -1, 0);
  pointed.radiusBase = 0.1;
  pointed.radiusTop = 0;
  pointed.height = 0.1;
  checkFrustumFill(pointed, std::vector<Scalar>(200, 0.004), 0.001);
  // Too full, or a body wider than the region: an error, not an endless loop.
  Frustum small;
  small.radiusBase = small.radiusTop = 0.01;
  small.height = 0.02;
  CHECK_THROWS_AS(randomFillFrustum(small, std::vector<Scalar>(100, 0.004), 1, 0), Error);
  Frustum thin = funnel;
  thin.height = 0.008;
  CHECK_THROWS_AS(randomFillFrustum(thin, radii, 1, 0), Error);
}

TEST_CASE("ring of plates: n plates around the axis, facing it, edge to edge") {
  const int n = 12;
  const double R = 0.2, hx = R * std::tan(M_PI / n);
  const Vec3 c(0.5, 0.1, -0.3), axis = Vec3(0, 1, 1).normalized();
  const auto ring = plateRing(c, axis, R, n, 0, 0.3);
  REQUIRE(ring.size() == std::size_t(n));
  for (int k = 0; k < n; ++k) {
    const PlatePose& p = ring[std::size_t(k)];
    const Vec3 r = p.position - c;
    CHECK(std::abs(r.dot(axis)) < 1e-15);
    CHECK(r.norm() == Approx(R).epsilon(1e-14));
    const Vec3 normal = p.orientation * Vec3::UnitZ(), along = p.orientation * Vec3::UnitX();
    CHECK((normal + r / R).norm() < 1e-14); // faces the axis
    CHECK(std::abs(along.dot(axis)) < 1e-14);
    // The +x edge of plate k meets the -x edge of plate k+1: a closed drum.
    const PlatePose& q = ring[std::size_t((k + 1) % n)];
    const Vec3 edgeK = p.position + hx * along;
    const Vec3 edgeNext = q.position - hx * (q.orientation * Vec3::UnitX());
    CHECK((edgeK - edgeNext).norm() < 1e-14);
  }
  // Tilted (a funnel): the faces look inwards and up by the tilt angle.
  const double tilt = 0.4;
  for (const PlatePose& p : plateRing(c, axis, R, 8, tilt)) {
    const Vec3 normal = p.orientation * Vec3::UnitZ();
    CHECK(normal.dot(axis) == Approx(std::sin(tilt)).epsilon(1e-14));
    const Vec3 radial = (p.position - c).normalized();
    CHECK(-normal.dot(radial) == Approx(std::cos(tilt)).epsilon(1e-14));
  }
  CHECK_THROWS_AS(plateRing(c, axis, R, 0), Error);
}

// Issue 17, point 7: boxes of +-1e19 m overflowed the 64-bit cell keys
// (UBSan, signed overflow at Generators.cpp:88); such a region is refused.
TEST_CASE("random fill refuses a region too wide for its cell keys") {
  const std::vector<Scalar> radii(3, 0.001);
  CHECK_THROWS_WITH(randomFill(Vec3::Constant(-1e19), Vec3::Constant(1e19), radii, 1, 0),
                    Catch::Contains("more than 2^40 bodies") && Catch::Contains("along x"));
  CHECK_THROWS_WITH(randomFill(Vec3(0, 0, 0), Vec3(1, 1, 1e19), radii, 1, 0),
                    Catch::Contains("along z"));
  // Far from the origin but small: fine (the keys are relative to the box).
  const auto p = randomFill(Vec3::Constant(1e12), Vec3::Constant(1e12 + 1), radii, 1, 0);
  CHECK(p.size() == 3);
}
