// The sieve size (the smallest square opening a convex body passes) against
// analytic values: a box a >= b >= c passes along its long axis, its b x c
// shadow square-on (side b) or, when thin, diagonally (side (b + c)/sqrt 2);
// a regular tetrahedron of edge 1 a square of side
// 1/sqrt(2) (its shadow along the line joining two opposite edges' midpoints
// is that square); for random hulls the found square holds the shadow, is no
// larger than dim_b, and no finer random search finds a smaller one.
#include "SieveSize.hpp"
#include "AggregateGenerator.hpp"
#include "Polyhedron.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace vedo;
using namespace vedo::poly;

namespace {
Scalar width(const std::vector<Vec3>& v, const Vec3& d) {
  Scalar lo = 1e300, hi = -1e300;
  for (const Vec3& p : v) lo = std::min(lo, p.dot(d)), hi = std::max(hi, p.dot(d));
  return hi - lo;
}
std::vector<Vec3> box(const Vec3& h, const Quat& q) {
  std::vector<Vec3> p;
  for (int k = 0; k < 8; ++k)
    p.push_back(q * Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
  return p;
}
} // namespace

TEST_CASE("sieve size: boxes and the regular tetrahedron", "[geometry]") {
  const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  CHECK(sieveSize(box(Vec3(1.5, 1.0, 0.5), q)).side == Approx(2.0).epsilon(1e-7));
  CHECK(sieveSize(box(Vec3(0.5, 0.5, 0.5), q)).side == Approx(1.0).epsilon(1e-7));
  CHECK(sieveSize(box(Vec3(0.2, 1.0, 0.9), q)).side == Approx(2.2 / std::sqrt(2.0)).epsilon(1e-7));
  // Regular tetrahedron of edge 1 (vertices of alternate cube corners / sqrt 2).
  std::vector<Vec3> tet;
  for (const Vec3& c : {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)})
    tet.push_back(q * (c / (2 * std::sqrt(2.0))));
  const SieveFit f = sieveSize(tet);
  CHECK(f.side == Approx(1 / std::sqrt(2.0)).epsilon(1e-7));
  // Its square: the two widths along the found axes fit it.
  CHECK(width(tet, f.axis1) <= f.side * (1 + 1e-12));
  CHECK(width(tet, f.axis2) <= f.side * (1 + 1e-12));
}

TEST_CASE("sieve size: random hulls", "[geometry]") {
  std::mt19937_64 rng(8);
  std::normal_distribution<Scalar> g;
  for (int trial = 0; trial < 12; ++trial) {
    AggregateSpec spec;
    spec.seed = 3000 + std::uint64_t(trial);
    spec.points = 8 + 2 * trial;
    spec.size = 0.01;
    const auto row = Polyhedron::rowFromPoints(aggregatePoints(spec), spec.size,
                                               Polyhedron::SizeBy::Intermediate, true);
    const ConvexMesh& m = Polyhedron::mesh(row.data());
    const SieveFit f = sieveSize(m.vertices);
    INFO("trial " << trial << " side " << f.side << " dim_b " << row[Polyhedron::DimB]);
    CHECK(f.side == Approx(row[Polyhedron::SieveSize]).epsilon(1e-9));
    CHECK(f.side <= row[Polyhedron::DimB] * (1 + 1e-12));
    CHECK(std::abs(f.axis1.dot(f.direction)) < 1e-12);
    CHECK(std::abs(f.axis2.dot(f.direction)) < 1e-12);
    CHECK(std::abs(f.axis1.dot(f.axis2)) < 1e-12);
    CHECK(width(m.vertices, f.axis1) <= f.side * (1 + 1e-12));
    CHECK(width(m.vertices, f.axis2) <= f.side * (1 + 1e-12));
    // Random frames never do better.
    Scalar best = 1e300;
    for (int k = 0; k < 20000; ++k) {
      Quat r(g(rng), g(rng), g(rng), g(rng));
      r.normalize();
      best = std::min(best, std::max(width(m.vertices, r * Vec3::UnitX()),
                                     width(m.vertices, r * Vec3::UnitY())));
    }
    CHECK(f.side <= best * (1 + 1e-9));
  }
  // Scaled by the sieve size: the row's sieve size is the size asked for.
  AggregateSpec spec;
  spec.seed = 77;
  spec.size = 4e-3;
  const auto row =
      Polyhedron::rowFromPoints(aggregatePoints(spec), spec.size, Polyhedron::SizeBy::Sieve);
  CHECK(row[Polyhedron::SieveSize] == spec.size);
  CHECK(sieveSize(Polyhedron::mesh(row.data()).vertices).side == Approx(spec.size).epsilon(1e-9));
  CHECK(row[Polyhedron::DimB] >= spec.size);
}
