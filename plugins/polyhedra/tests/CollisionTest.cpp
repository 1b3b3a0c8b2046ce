// The SAT depth and normal for random poses of two random hulls against two
// independent methods. The penetration depth is the minimum over unit
// directions u of h_A(u) + h_B(-u) (support functions): (1) exactly, as the
// nearest face of the hull of all vertex differences a - b (the Minkowski
// difference) to the origin; (2) a dense Fibonacci sphere refined by a
// pattern search, which can only find a larger value (it may stall on the
// ridges of a max of linear functions), so SAT must never exceed it.
#include "AggregateGenerator.hpp"
#include "ConvexCollision.hpp"
#include "Hull.hpp"
#include "Polyhedron.hpp"
#include "PolyhedronPolyhedronDetector.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace vedo;
using namespace vedo::poly;

namespace {
struct Placed {
  std::vector<Vec3> v;
  Scalar support(const Vec3& d) const {
    Scalar s = -1e300;
    for (const Vec3& x : v) s = std::max(s, x.dot(d));
    return s;
  }
};

Scalar overlapAlong(const ConvexMesh& A, const Placed& B, const Vec3& u) {
  return A.support(u) + B.support(-u);
}

// Minimum of overlapAlong over the sphere and its direction.
std::pair<Scalar, Vec3> bruteForce(const ConvexMesh& A, const Placed& B) {
  const int N = 20000;
  std::vector<std::pair<Scalar, Vec3>> cand;
  for (int k = 0; k < N; ++k) {
    const Scalar z = 1 - 2 * (k + 0.5) / N, r = std::sqrt(1 - z * z);
    const Scalar ph = k * M_PI * (3 - std::sqrt(5.0));
    const Vec3 u(r * std::cos(ph), r * std::sin(ph), z);
    cand.push_back({overlapAlong(A, B, u), u});
  }
  std::partial_sort(cand.begin(), cand.begin() + 8, cand.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::pair<Scalar, Vec3> best = cand[0];
  for (int c = 0; c < 8; ++c) {
    Vec3 u = cand[std::size_t(c)].second;
    Scalar f = cand[std::size_t(c)].first;
    for (Scalar step = 0.02; step > 1e-10;) {
      const Vec3 e1 = u.unitOrthogonal(), e2 = u.cross(e1);
      bool improved = false;
      for (int d = 0; d < 8; ++d) {
        const Scalar ang = d * M_PI / 4;
        const Vec3 w = (u + step * (std::cos(ang) * e1 + std::sin(ang) * e2)).normalized();
        const Scalar fw = overlapAlong(A, B, w);
        if (fw < f) f = fw, u = w, improved = true;
      }
      if (!improved) step *= 0.5;
    }
    if (f < best.first) best = {f, u};
  }
  return best;
}
} // namespace

TEST_CASE("SAT depth and normal agree with a brute-force support search", "[collision]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<Scalar> g;
  int touching = 0;
  for (int trial = 0; trial < 60; ++trial) {
    AggregateSpec sa, sb;
    sa.seed = 100 + std::uint64_t(trial);
    sb.seed = 500 + std::uint64_t(trial);
    sa.size = 0.01;
    sb.size = 0.006 + 0.0001 * trial;
    sa.points = 10 + trial % 20;
    sb.points = 8 + trial % 15;
    const auto ra = Polyhedron::rowFromPoints(aggregatePoints(sa), sa.size);
    const auto rb = Polyhedron::rowFromPoints(aggregatePoints(sb), sb.size);
    const ConvexMesh& A = Polyhedron::mesh(ra.data());
    const ConvexMesh& B = Polyhedron::mesh(rb.data());
    Quat q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    const Mat3 R = q.toRotationMatrix();
    Vec3 dir(g(rng), g(rng), g(rng));
    dir.normalize();
    // Bring B in along dir until the SAT says it touches, then push a bit further.
    Scalar dist = A.radius + B.radius;
    while (separation(A, B, R, dist * dir).distance > 0) dist *= 0.98;
    dist -= 0.0002 * Scalar(trial % 5);
    const Vec3 t = dist * dir;
    const Separation s = separation(A, B, R, t);
    Placed P;
    for (const Vec3& v : B.vertices) P.v.push_back(R * v + t);
    const auto bf = bruteForce(A, P);
    std::vector<Vec3> diff;
    for (const Vec3& a : A.vertices)
      for (const Vec3& b : P.v) diff.push_back(a - b);
    Scalar exact = 1e300;
    Vec3 exactAxis = Vec3::Zero();
    for (const auto& tri : convexHull(diff)) {
      const Vec3& p0 = diff[std::size_t(tri[0])];
      const Vec3 nrm =
          (diff[std::size_t(tri[1])] - p0).cross(diff[std::size_t(tri[2])] - p0).normalized();
      if (nrm.dot(p0) < exact) exact = nrm.dot(p0), exactAxis = nrm;
    }
    INFO("trial " << trial << " SAT depth " << -s.distance << " Minkowski " << exact << " search "
                  << bf.first);
    CHECK(std::abs(-s.distance - exact) < 1e-9 * A.radius);
    // The axis is the minimum's: the Minkowski difference reaches exactly the
    // depth along it. (Compared as a support value, not as a direction: two
    // faces within rounding of the same depth make either axis right.)
    Scalar alongAxis = -1e300;
    for (const Vec3& d : diff) alongAxis = std::max(alongAxis, s.axis.dot(d));
    CHECK(std::abs(alongAxis - exact) < 1e-9 * A.radius);
    CHECK(s.axis.dot(exactAxis) > 0); // and it faces the same way
    CHECK(-s.distance <= bf.first + 1e-12);
    CHECK(-s.distance >= bf.first - 1e-3 * A.radius); // the search gets close
    // The manifold: normal from B to A. collide() prefers a face axis to a
    // deeper-by-less-than-tol one (a manifold, and no flicker at rest), so its
    // axis is the minimum's or one within tol of it; every point's depth is at
    // most the depth along that axis.
    Manifold m;
    REQUIRE(collide(A, B, R, t, 0, m));
    CHECK(m.count >= 1);
    const Scalar tol = 1e-4 * std::min(A.radius, B.radius);
    Scalar alongNormal = -1e300;
    for (const Vec3& d : diff) alongNormal = std::max(alongNormal, -m.normal.dot(d));
    CHECK(alongNormal >= exact - 1e-9 * A.radius);
    CHECK(alongNormal <= exact + tol);
    for (int k = 0; k < m.count; ++k) CHECK(m.depth[k] <= alongNormal + 1e-12);
    touching += m.count;
  }
  CHECK(touching > 60);
}

TEST_CASE("face-face contacts give a 4-point manifold", "[collision]") {
  const ConvexMesh A = boxMesh(Vec3(0.005, 0.005, 0.005));
  const ConvexMesh B = boxMesh(Vec3(0.01, 0.01, 0.002));
  Manifold m;
  // B flat under A, overlapping by 1e-5, turned 10 degrees about z.
  const Mat3 R = Eigen::AngleAxisd(0.17, Vec3::UnitZ()).toRotationMatrix();
  REQUIRE(collide(A, B, R, Vec3(0.001, 0, -0.007 + 1e-5), 0, m));
  CHECK(m.count == 4);
  CHECK(m.normal.dot(Vec3::UnitZ()) == Approx(1.0));
  for (int k = 0; k < m.count; ++k) CHECK(m.depth[k] == Approx(1e-5).epsilon(1e-9));
  // Edge on face: two points.
  const Mat3 R2 = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
  const ConvexMesh C = boxMesh(Vec3(0.004, 0.002, 0.002));
  REQUIRE(collide(A, C, R2, Vec3(0, 0, -0.005 - 0.002 * std::sqrt(2.0) + 1e-5), 0, m));
  CHECK(m.count == 2);
}

TEST_CASE("polyhedron-polyhedron detector: its early rejections drop no touching pair",
          "[collision]") {
  // The detector rejects on bounding spheres, then on B's bounding box in A's
  // frame against A's, before the separating axes; for poses from well apart
  // to overlapping it must give exactly what the mesh-mesh collision gives.
  std::mt19937_64 rng(5);
  std::normal_distribution<Scalar> g;
  std::uniform_real_distribution<Scalar> u(0, 1);
  ShapeTable table;
  table.stride = Polyhedron::RowSize;
  PolyhedronPolyhedronDetector detector{Params()};
  int touching = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    AggregateSpec sa, sb;
    sa.seed = 900 + std::uint64_t(trial);
    sb.seed = 1900 + std::uint64_t(trial);
    sa.size = 0.008;
    sb.size = 0.003 + 0.00002 * trial;
    table.data.clear();
    const auto ra = Polyhedron::rowFromPoints(aggregatePoints(sa), sa.size);
    const auto rb = Polyhedron::rowFromPoints(aggregatePoints(sb), sb.size);
    table.addRow(ra);
    table.addRow(rb);
    const ConvexMesh& A = Polyhedron::mesh(ra.data());
    const ConvexMesh& B = Polyhedron::mesh(rb.data());
    Quat qa(g(rng), g(rng), g(rng), g(rng)), qb(g(rng), g(rng), g(rng), g(rng));
    qa.normalize();
    qb.normalize();
    Vec3 dir(g(rng), g(rng), g(rng));
    dir.normalize();
    const Vec3 xa(g(rng), g(rng), g(rng));
    const Vec3 xb = xa + (0.3 + 0.8 * u(rng)) * (A.radius + B.radius) * dir;
    BodyStore b;
    b.resize(2);
    b.x[0] = xa, b.q[0] = qa, b.shapeRow[0] = 0;
    b.x[1] = xb, b.q[1] = qb, b.shapeRow[1] = 1;
    InteractionContext ctx;
    ctx.bodies = &b;
    ctx.shapeA = ctx.shapeB = &table;
    ctx.maxGap = trial % 2 ? 1e-4 : 0.0;
    std::vector<Contact> store(16);
    ContactBuffer out(store.data(), store.size());
    const PairRef pair{0, 1, 0};
    detector.detect(ctx, &pair, 0, 1, out);
    const Mat3 Ra = qa.toRotationMatrix(), Rb = qb.toRotationMatrix();
    Manifold m;
    const bool hit = collide(A, B, Ra.transpose() * Rb, Ra.transpose() * (xb - xa), ctx.maxGap, m);
    INFO("trial " << trial);
    REQUIRE(out.size() == std::size_t(hit ? m.count : 0));
    for (int k = 0; k < (hit ? m.count : 0); ++k) {
      CHECK((store[std::size_t(k)].ri + xa - (xa + Ra * m.point[k])).norm() < 1e-14);
      CHECK(store[std::size_t(k)].n.dot(Ra * m.normal) > 1 - 1e-12);
      CHECK(store[std::size_t(k)].overlap == m.depth[k]);
    }
    touching += hit;
    rejected += !hit;
  }
  CHECK(touching > 50);
  CHECK(rejected > 50);
}
