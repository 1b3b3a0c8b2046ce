// The rounded plate: parameters, mass properties against Monte Carlo
// integration, bounds, and the sphere-rounded-plate detector against a
// brute-force search over the swept rectangle sampled densely (the rounded
// plate is the set of points within `radius` of that rectangle).
#include "RoundedPlate.hpp"
#include "SphereRoundedPlateDetector.hpp"
#include "WallTestSupport.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace walltest;
using vedo::walls::RoundedPlate;
using vedo::walls::SphereRoundedPlateDetector;

namespace {
// Distance from p (plate frame) to the rectangle [-a, a] x [-b, b] x {0},
// by a grid of cells x cells points; `spacing` bounds its excess.
Scalar sampledCoreDistance(const Vec3& p, Scalar a, Scalar b, int cells, Scalar& spacing) {
  Scalar best = INFINITY;
  for (int s = 0; s <= cells; ++s)
    for (int t = 0; t <= cells; ++t)
      best = std::min(best, (Vec3(-a + 2 * a * s / cells, -b + 2 * b * t / cells, 0) - p).norm());
  spacing = std::hypot(a, b) / cells;
  return best;
}
} // namespace

TEST_CASE("rounded-plate parameters: half lengths and radius required and positive", "[walls]") {
  RoundedPlate plate{Params()};
  const ParamSpecs specs = RoundedPlate::specs();
  const RawParams ok{{"half_length_x", rawScalar(1.5)},
                     {"half_length_y", rawScalar(0.5)},
                     {"radius", rawScalar(0.1)}};
  CHECK(plate.shapeRow(Params::validate(specs, ok, {}, "rounded-plate")) ==
        std::vector<Scalar>{1.5, 0.5, 0.1});
  for (const char* name : {"half_length_x", "half_length_y", "radius"}) {
    INFO(name);
    RawParams zero = ok, missing = ok;
    zero[name] = rawScalar(0.0);
    missing.erase(name);
    CHECK_THROWS_AS(Params::validate(specs, zero, {}, "rounded-plate"), InputError);
    CHECK_THROWS_AS(Params::validate(specs, missing, {}, "rounded-plate"), InputError);
  }
  CHECK(plate.rowNames().size() == RoundedPlate::RowSize);
}

TEST_CASE("rounded-plate mass properties match Monte Carlo integration", "[walls]") {
  RoundedPlate plate{Params()};
  const Scalar cases[][3] = {{0.7, 0.3, 0.1}, {0.2, 0.5, 0.4}, {0.05, 0.05, 1.0}};
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  for (const auto& row : cases) {
    INFO("row " << row[0] << " " << row[1] << " " << row[2]);
    const MassProperties m = plate.massProperties(row);
    // Uniform points in the bounding box; inside when within radius of the
    // rectangle (clamping a point onto it gives its nearest point).
    const Vec3 box(row[0] + row[2], row[1] + row[2], row[2]);
    const int samples = 2000000;
    Scalar hits = 0;
    Vec3 second = Vec3::Zero();
    for (int k = 0; k < samples; ++k) {
      const Vec3 p = box.cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
      const Vec3 c(std::max(-row[0], std::min(row[0], p.x())),
                   std::max(-row[1], std::min(row[1], p.y())), 0);
      if ((p - c).norm() > row[2]) continue;
      hits += 1;
      second += p.cwiseProduct(p);
    }
    second /= hits;
    const Scalar volume = 8 * box.prod() * hits / samples;
    // Statistical errors of about 1e-3 at this sample count.
    CHECK(m.volume == Approx(volume).epsilon(4e-3));
    CHECK(m.inertiaPerMass.x() == Approx(second.y() + second.z()).epsilon(4e-3));
    CHECK(m.inertiaPerMass.y() == Approx(second.x() + second.z()).epsilon(4e-3));
    CHECK(m.inertiaPerMass.z() == Approx(second.x() + second.y()).epsilon(4e-3));
    // The Steiner formula for the volume, exactly.
    CHECK(m.volume ==
          Approx(8 * row[0] * row[1] * row[2] + M_PI * row[2] * row[2] / 2 * 4 * (row[0] + row[1]) +
                 4.0 / 3.0 * M_PI * std::pow(row[2], 3))
              .epsilon(1e-12));
    CHECK(m.boundingRadius == Approx(std::hypot(row[0], row[1]) + row[2]));
  }
}

TEST_CASE("rounded-plate bounds contain its surface tightly", "[walls][property]") {
  RoundedPlate plate{Params()};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Scalar> u(-1, 1), size(0.1, 2.0);
  BodyStore b;
  b.resize(1);
  for (int pose = 0; pose < 200; ++pose) {
    b.x[0] = Vec3(u(rng), u(rng), u(rng)) * 5;
    b.q[0] = randomRotation(rng);
    const Scalar row[] = {size(rng), size(rng), 0.3 * size(rng)};
    Vec3 lo, hi;
    plate.bounds(b, 0, row, lo, hi);
    // The extremes along each world axis: a corner's centre plus radius.
    for (int k = 0; k < 3; ++k) {
      Scalar most = -INFINITY;
      for (int c = 0; c < 4; ++c) {
        const Vec3 corner(c & 1 ? row[0] : -row[0], c & 2 ? row[1] : -row[1], 0);
        most = std::max(most, (b.q[0] * corner)[k]);
      }
      INFO("pose " << pose << " axis " << k);
      CHECK(hi[k] - b.x[0][k] == Approx(most + row[2]).epsilon(1e-12));
      CHECK(b.x[0][k] - lo[k] == Approx(most + row[2]).epsilon(1e-12));
    }
  }
}

TEST_CASE("sphere-rounded-plate matches the nearest sampled point over random poses",
          "[walls][property]") {
  const std::size_t n = 1500;
  std::mt19937_64 rng(808);
  std::uniform_real_distribution<Scalar> u(-1, 1), half(0.2, 2.0), radius(0.05, 0.5);
  Batch t;
  t.resize(n);
  t.ctx.maxGap = INFINITY; // every pair commits, so record k is pair k
  RoundedPlate plate{Params()};
  std::vector<Vec3> localCentre(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<Scalar> row{half(rng), half(rng), 0.02 + 0.3 * std::abs(u(rng))};
    const Scalar r = radius(rng);
    const Vec3 reach(row[0] + row[2] + 1.5 * r, row[1] + row[2] + 1.5 * r, row[2] + 1.5 * r);
    localCentre[k] = reach.cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Quat q = randomRotation(rng);
    const Vec3 xj = Vec3(u(rng), u(rng), u(rng)) * 10;
    t.setWall(k, xj, q, row, plate.massProperties(row.data()).boundingRadius);
    t.setSphere(k, xj + q * localCentre[k], r);
  }
  REQUIRE(t.run(SphereRoundedPlateDetector(), 4) == n);
  int inside = 0, rounded = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Contact& c = t.storage[k];
    const Index i = t.sphere(k), j = t.wall(k);
    const Vec3 &xi = t.bodies.x[i], &xj = t.bodies.x[j];
    const Scalar r = t.bodies.radius[i];
    const Scalar* row = t.walls.row(t.bodies.shapeRow[j]);
    const Vec3 lc = localCentre[k];
    INFO("pose " << k << " local centre " << lc.transpose());
    REQUIRE(c.pair == 4 + k);
    CHECK(c.i == i);
    CHECK(c.j == j);
    CHECK(c.n.norm() == Approx(1).margin(1e-12));
    // The record's rectangle point: the centre moved back along n by its
    // distance to the surface plus the radius.
    const Scalar dist = r - c.overlap;
    const Vec3 core = t.bodies.q[j].conjugate() * (xi - (dist + row[2]) * c.n - xj);
    CHECK(std::abs(core.z()) < 1e-9);
    CHECK(std::abs(core.x()) <= row[0] + 1e-9);
    CHECK(std::abs(core.y()) <= row[1] + 1e-9);
    Scalar spacing;
    const Scalar nearest = sampledCoreDistance(lc, row[0], row[1], 100, spacing);
    CHECK(dist + row[2] <= nearest + 1e-9);
    CHECK(dist + row[2] >= nearest - spacing - 1e-9);
    // Inside when the rectangle is nearer than the radius.
    if (nearest < row[2]) {
      CHECK(dist < 0);
      ++inside;
    }
    if (nearest - spacing > row[2]) CHECK(dist > 0);
    const bool beyond = std::abs(lc.x()) > row[0] || std::abs(lc.y()) > row[1];
    CHECK(c.radius == Approx(beyond ? r * row[2] / (r + row[2]) : r));
    rounded += beyond;
    CHECK((xi + c.ri - (xj + c.rj)).norm() < 1e-12);
    CHECK((c.ri + (r - 0.5 * c.overlap) * c.n).norm() < 1e-12);
  }
  CHECK(inside > 20);
  CHECK(rounded > 300);
}

TEST_CASE("sphere-rounded-plate analytic cases: a face, an edge, a corner", "[walls]") {
  Batch t;
  t.resize(1);
  t.ctx.maxGap = 0;
  t.setWall(0, Vec3(1, 2, 3), Quat::Identity(), {1.0, 2.0, 0.2}, std::sqrt(5.0) + 0.2);
  struct Case {
    Vec3 local, normal;
    Scalar overlap;
  };
  const Scalar s = std::sqrt(0.5);
  const Case cases[] = {{Vec3(0.1, 0.2, 0.6), Vec3(0, 0, 1), 0.1},
                        {Vec3(0.1, 0.2, -0.65), Vec3(0, 0, -1), 0.05},
                        {Vec3(1.5, 0.0, 0.0), Vec3(1, 0, 0), 0.2},
                        {Vec3(0.3, 2.0 + 0.4 * s, 0.4 * s), Vec3(0, s, s), 0.3},
                        {Vec3(-1.4, -2.0, 0.0), Vec3(-1, 0, 0), 0.3}};
  for (const Case& cs : cases) {
    t.spheres = ShapeTable();
    t.setSphere(0, Vec3(1, 2, 3) + cs.local, 0.5);
    INFO("local " << cs.local.transpose());
    REQUIRE(t.run(SphereRoundedPlateDetector()) == 1);
    CHECK((t.storage[0].n - cs.normal).norm() < 1e-12);
    CHECK(t.storage[0].overlap == Approx(cs.overlap).margin(1e-12));
  }
}
