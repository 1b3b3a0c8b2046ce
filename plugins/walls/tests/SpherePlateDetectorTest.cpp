// The sphere-plate detector against a brute-force search over sampled points
// of the plate's surface, over random poses of thin and thick plates.
#include "SpherePlateDetector.hpp"
#include "Plate.hpp"
#include "WallTestSupport.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::Plate;
using vedo::walls::SpherePlateDetector;

namespace {
// Grid points (ends included) on every face of the box of half extents h, in
// its own frame; `spacing` gets the farthest any surface point is from one.
std::vector<Vec3> sampleBox(const Vec3& h, int cells, Scalar& spacing) {
  std::vector<Vec3> pts;
  spacing = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const Scalar da = 2 * h[a] / cells, db = 2 * h[b] / cells;
    spacing = std::max(spacing, 0.5 * std::hypot(da, db));
    for (Scalar side : {-1.0, 1.0})
      for (int s = 0; s <= cells; ++s)
        for (int t = 0; t <= cells; ++t) {
          Vec3 p;
          p[axis] = side * h[axis];
          p[a] = -h[a] + s * da;
          p[b] = -h[b] + t * db;
          pts.push_back(p);
        }
  }
  return pts;
}
} // namespace

TEST_CASE("sphere-plate matches the nearest sampled surface point over random poses",
          "[walls][property]") {
  const std::size_t n = 1500;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<Scalar> u(-1, 1), half(0.2, 2.0), radius(0.05, 0.5);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = INFINITY; // every pair commits, so record k is pair k
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Scalar thickness = k % 2 ? 0.0 : 0.05 + 0.5 * std::abs(u(rng));
    const std::vector<Scalar> row{half(rng), half(rng), thickness};
    const Vec3 h = Plate::halfExtents(row.data());
    const Scalar r = radius(rng);
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    localCentre[k] = (h + Vec3::Constant(1.5 * r)).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    t.setWall(k, xj, q, row, h.norm());
    t.setSphere(k, xj + q * localCentre[k], r);
  }
  const Index firstPair = 77;
  REQUIRE(t.run(SpherePlateDetector(), firstPair) == n);

  int inside = 0, edges = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = t.storage[k];
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Quat& q = t.bodies.q[j];
    const Scalar r = t.bodies.radius[i];
    const Vec3 h = Plate::halfExtents(t.walls.row(t.bodies.shapeRow[j]));
    INFO("pose " << k << " local centre " << localCentre[k].transpose() << " h " << h.transpose());
    REQUIRE(c.pair == firstPair + k);
    CHECK(c.slot == firstPair + k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    CHECK(c.radius == r);

    // The wall point the record implies must lie on the plate's surface...
    const Scalar dist = r - c.overlap;
    const Vec3 wallPoint = q.conjugate() * (xi - dist * c.n - xj);
    CHECK((wallPoint.cwiseAbs() - h).maxCoeff() < 1e-9);
    CHECK((h - wallPoint.cwiseAbs()).minCoeff() < 1e-9);
    // ...and no sampled surface point may be nearer to the centre.
    Scalar spacing;
    Scalar nearest = INFINITY;
    for (const Vec3& s : sampleBox(h, 40, spacing))
      nearest = std::min(nearest, (s - localCentre[k]).norm());
    CHECK(std::abs(dist) <= nearest + 1e-9);
    CHECK(std::abs(dist) >= nearest - spacing - 1e-9);
    const bool in = (localCentre[k].cwiseAbs() - h).maxCoeff() < 0;
    CHECK((dist < 0) == in);
    inside += in;

    // A centre over the face of a thin plate gets the face normal of its side.
    const Vec3 lc = localCentre[k];
    if (h.z() == 0 && std::abs(lc.x()) < h.x() && std::abs(lc.y()) < h.y()) {
      CHECK((c.n - (lc.z() < 0 ? -1.0 : 1.0) * (q * Vec3::UnitZ())).norm() < 1e-12);
    } else if (h.z() == 0) {
      ++edges;
    }
    // One contact point seen from both bodies, halfway into the overlap.
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
  }
  // The poses must exercise deep contacts and edge/corner contacts too.
  CHECK(inside > 20);
  CHECK(edges > 100);
}

TEST_CASE("sphere-plate analytic cases: both faces, the plane of the plate, a corner", "[walls]") {
  Batch t;
  t.resize(1);
  t.ctx.maxGap = INFINITY;
  t.setWall(0, Vec3(1, 2, 3), Quat::Identity(), {1.0, 2.0, 0.0}, std::sqrt(5.0));
  struct Case {
    Vec3 local, normal;
    Scalar overlap;
  };
  const Case cases[] = {{Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), 0.2},
                        {Vec3(0.1, 0.2, -0.3), Vec3(0, 0, -1), 0.2},
                        {Vec3(0.1, 0.2, 0.0), Vec3(0, 0, 1), 0.5},
                        {Vec3(1.3, 2.4, 0.0), Vec3(0.6, 0.8, 0), 0.0},
                        {Vec3(-1.3, 0.0, 0.0), Vec3(-1, 0, 0), 0.2}};
  for (const Case& cs : cases) {
    t.spheres = ShapeTable();
    t.setSphere(0, Vec3(1, 2, 3) + cs.local, 0.5);
    REQUIRE(t.run(SpherePlateDetector()) == 1);
    INFO("local " << cs.local.transpose());
    CHECK((t.storage[0].n - cs.normal).norm() < 1e-12);
    CHECK(t.storage[0].overlap == Approx(cs.overlap).margin(1e-12));
  }
}

TEST_CASE("sphere-plate commits only gaps below maxGap", "[walls]") {
  Batch t;
  t.resize(1);
  t.setWall(0, Vec3::Zero(), Quat(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized())),
            {1.0, 1.0, 0.2}, 1.5);
  // Gap 0.1 above the top face.
  t.setSphere(0, t.bodies.q[1] * Vec3(0.2, -0.3, 0.1 + 0.5 + 0.1), 0.5);
  for (Scalar maxGap : {0.0, 0.09, 0.11, 2.0}) {
    t.ctx.maxGap = maxGap;
    INFO("maxGap " << maxGap);
    CHECK(t.run(SpherePlateDetector()) == (maxGap > 0.1 ? 1u : 0u));
  }
}

TEST_CASE("sphere-plate applies the periodic image shift to the plate", "[walls]") {
  Batch t;
  t.resize(1);
  const std::vector<Vec3> images{Vec3::Zero(), Vec3(10, 0, 0)};
  t.ctx.images = images.data();
  t.ctx.maxGap = 0;
  t.setWall(0, Vec3::Zero(), Quat::Identity(), {1.0, 1.0, 0.0}, 1.5);
  t.setSphere(0, Vec3(10, 0, 0.4), 0.5);
  CHECK(t.run(SpherePlateDetector()) == 0);
  t.pairs[0].image = 1;
  REQUIRE(t.run(SpherePlateDetector()) == 1);
  CHECK(t.storage[0].overlap == Approx(0.1));
  CHECK((t.storage[0].rj - Vec3(0, 0, -0.05)).norm() < 1e-12);
}
