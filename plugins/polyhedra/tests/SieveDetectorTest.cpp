// The polyhedron-sieve detector (the polyhedron placed once in the sieve's
// frame, wires culled by its bounding box there) against two independent
// evaluations, for random poses of random hulls over a randomly placed sieve:
// (1) every wire of the sieve, none culled, as a box mesh collided with the
//     polyhedron in the polyhedron's frame (ConvexCollision's mesh-mesh path),
//     more than kMaxPoints reduced to the deepest and those farthest from the
//     ones kept; the detector must return the same points, depths and normals;
// (2) per overlapping wire, the exact penetration depth and axis from the
//     hull of the vertex differences (the Minkowski difference): the SAT
//     depth and axis match them, the manifold's normal is that axis and no
//     point is deeper.
#include "AggregateGenerator.hpp"
#include "ConvexCollision.hpp"
#include "Hull.hpp"
#include "Polyhedron.hpp"
#include "PolyhedronSieveDetector.hpp"
#include "Sieve.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace vedo;
using namespace vedo::poly;

namespace {
struct RefPoint {
  Vec3 p, n;
  Scalar depth;
  int order;
};

struct Wire {
  Vec3 centre, half;
};

// Every box of the sieve, in the detector's order (x wires, then y segments).
std::vector<Wire> allWires(const Scalar* sv) {
  const Scalar w = sv[Sieve::Wire], hw = 0.5 * w;
  const WireLines lx(sv[Sieve::HalfX], w, sv[Sieve::Opening]);
  const WireLines ly(sv[Sieve::HalfY], w, sv[Sieve::Opening]);
  std::vector<Wire> out;
  for (int a = 0; a < ly.count; ++a) out.push_back({Vec3(0, ly.at(a), 0), Vec3(lx.h, hw, hw)});
  for (int a = 0; a < lx.count; ++a)
    for (int s = 0; s + 1 < ly.count; ++s) {
      const Scalar y0 = ly.at(s) + hw, y1 = ly.at(s + 1) - hw;
      if (y1 > y0)
        out.push_back({Vec3(lx.at(a), 0.5 * (y0 + y1), 0), Vec3(hw, 0.5 * (y1 - y0), hw)});
    }
  return out;
}

// Exact penetration depth (positive) and axis (from A towards B) of two vertex
// sets: the face of the hull of a - b nearest the origin.
std::pair<Scalar, Vec3> minkowski(const std::vector<Vec3>& A, const std::vector<Vec3>& B) {
  std::vector<Vec3> diff;
  for (const Vec3& a : A)
    for (const Vec3& b : B) diff.push_back(a - b);
  Scalar best = 1e300;
  Vec3 axis = Vec3::Zero();
  for (const auto& tri : convexHull(diff)) {
    const Vec3& p0 = diff[std::size_t(tri[0])];
    const Vec3 nrm =
        (diff[std::size_t(tri[1])] - p0).cross(diff[std::size_t(tri[2])] - p0).normalized();
    if (nrm.dot(p0) < best) best = nrm.dot(p0), axis = nrm;
  }
  return {best, axis};
}
} // namespace

TEST_CASE("sieve detector: culled wires in the sieve frame = every wire as a mesh", "[sieve]") {
  std::mt19937_64 rng(29);
  std::normal_distribution<Scalar> g;
  std::uniform_real_distribution<Scalar> u(-1, 1);
  const Scalar opening = 4.75e-3, wire = 1.4e-3, half = 0.02;
  const std::vector<Scalar> sieveRow = {half, half, opening, wire};
  ShapeTable polyTable, sieveTable;
  polyTable.stride = Polyhedron::RowSize;
  sieveTable.stride = Sieve::RowSize;
  sieveTable.addRow(sieveRow);
  const std::vector<Wire> wires = allWires(sieveRow.data());
  PolyhedronSieveDetector detector{Params()};
  int touching = 0, multiWire = 0, exactChecked = 0, truncated = 0, deep = 0, same = 0;
  for (int trial = 0; trial < 300; ++trial) {
    AggregateSpec spec;
    spec.seed = 700 + std::uint64_t(trial);
    spec.points = 8 + trial % 20;
    spec.size = opening * (0.4 + 2.6 * (trial % 17) / 16.0);
    const std::vector<Scalar> row = Polyhedron::rowFromPoints(aggregatePoints(spec), spec.size);
    polyTable.data.clear();
    polyTable.addRow(row);
    const ConvexMesh& mesh = Polyhedron::mesh(row.data());
    // The sieve anywhere, the polyhedron near its screen in the sieve frame
    // (borders included), both in random orientations.
    Quat qs(g(rng), g(rng), g(rng), g(rng)), qp(g(rng), g(rng), g(rng), g(rng));
    qs.normalize();
    qp.normalize();
    const Vec3 xs(u(rng), u(rng), u(rng));
    const Scalar reach = 0.5 * wire + mesh.radius;
    Vec3 local(1.1 * half * u(rng), 1.1 * half * u(rng), 0.8 * reach * u(rng));
    if (trial % 2 == 0) {
      // Resting on the screen from above, a shallow overlap (as in a run).
      Scalar below = 0;
      for (const Vec3& v : mesh.vertices) below = std::max(below, -(qs.conjugate() * (qp * v)).z());
      local.z() = 0.5 * wire + below - 3e-4 * 0.5 * (1 + u(rng));
    }
    const Vec3 xp = xs + qs * local;
    BodyStore b;
    b.resize(2);
    b.x[0] = xp, b.q[0] = qp, b.shapeRow[0] = 0;
    b.x[1] = xs, b.q[1] = qs, b.shapeRow[1] = 0;
    InteractionContext ctx;
    ctx.bodies = &b;
    ctx.shapeA = &polyTable;
    ctx.shapeB = &sieveTable;
    ctx.maxGap = trial % 3 == 0 ? 2e-4 : 0.0;
    std::vector<Contact> store(64);
    ContactBuffer out(store.data(), store.size());
    const PairRef pair{0, 1, 0};
    detector.detect(ctx, &pair, 0, 1, out);

    // (1) Every wire, as the mesh-mesh path in the polyhedron's frame.
    const Mat3 Ri = qp.toRotationMatrix(), Rj = qs.toRotationMatrix();
    std::vector<RefPoint> ref;
    int order = 0, wiresTouched = 0;
    for (const Wire& wr : wires) {
      const ConvexMesh box = boxMesh(wr.half);
      Manifold m;
      if (!collide(mesh, box, Ri.transpose() * Rj, Ri.transpose() * (xs + Rj * wr.centre - xp),
                   ctx.maxGap, m))
        continue;
      ++wiresTouched;
      for (int q = 0; q < m.count; ++q)
        ref.push_back({xp + Ri * m.point[q], Ri * m.normal, m.depth[q], order++});
      // (2) The exact depth and axis of this polyhedron-wire pair, when they overlap.
      std::vector<Vec3> va, vb;
      for (const Vec3& v : mesh.vertices) va.push_back(xp + Ri * v);
      for (const Vec3& v : box.vertices) vb.push_back(xs + Rj * (wr.centre + v));
      const auto [depth, axis] = minkowski(va, vb);
      if (depth > 1e-9) {
        ++exactChecked;
        const Separation sep =
            separation(mesh, box, Ri.transpose() * Rj, Ri.transpose() * (xs + Rj * wr.centre - xp));
        INFO("trial " << trial << " exact depth " << depth << " SAT " << -sep.distance);
        CHECK(std::abs(-sep.distance - depth) < 1e-9 * mesh.radius);
        CHECK((Ri * sep.axis).dot(axis) > 1 - 1e-9);
        // The manifold's normal: the exact axis, or (faces are preferred
        // within 1e-4 of the smaller radius) an axis that overlaps as little
        // within that tolerance; no point deeper than that.
        const Scalar tol = 1e-4 * std::min(mesh.radius, wr.half.norm());
        const Vec3 nw = Ri * m.normal; // from the wire towards the polyhedron
        Scalar wireMax = -1e300, polyMin = 1e300;
        for (const Vec3& v : vb) wireMax = std::max(wireMax, v.dot(nw));
        for (const Vec3& v : va) polyMin = std::min(polyMin, v.dot(nw));
        CHECK(wireMax - polyMin <= depth + tol);
        for (int q = 0; q < m.count; ++q) CHECK(m.depth[q] <= depth + tol);
      }
    }
    INFO("trial " << trial << " size " << spec.size << " wires " << wiresTouched);
    Scalar refDeepest = -1e300;
    for (const RefPoint& r : ref) refDeepest = std::max(refDeepest, r.depth);
    const bool truncate = ref.size() > PolyhedronSieveDetector::kMaxPoints;
    if (truncate || refDeepest > 5e-4) {
      // More points than kept: reduced to the deepest and those farthest from
      // the ones kept. Or a deep overlap (a few tenths of a mm, far beyond a
      // real contact): the wire's clipped polygon has more than 4 points and
      // the 4 that span it most may differ between the two frames by round-off.
      // Near ties may go either way, so check that the kept points are among
      // the candidates, in order, the deepest kept.
      truncated += truncate;
      deep += !truncate;
      REQUIRE(out.size() == std::min<std::size_t>(ref.size(), PolyhedronSieveDetector::kMaxPoints));
      Scalar kept = -1e300;
      for (std::size_t k = 0; k < out.size(); ++k) {
        const Contact& c = store[k];
        kept = std::max(kept, c.overlap);
        bool found = false, onWire = false;
        for (const RefPoint& r : ref) {
          const bool sameWire = c.n.dot(r.n) > 1 - 1e-12; // one normal per wire manifold
          onWire = onWire || (sameWire && c.overlap <= refDeepest + 1e-12);
          found = found || (sameWire && (c.ri + xp - r.p).norm() < 1e-12 &&
                            std::abs(c.overlap - r.depth) < 1e-12);
        }
        CHECK(onWire);
        if (refDeepest <= 5e-4) CHECK(found);
        CHECK(c.slot == Index(k));
        if (k > 0) CHECK(store[k - 1].slot < c.slot);
      }
      CHECK(kept == Approx(refDeepest).epsilon(1e-12));
    } else {
      ++same;
      REQUIRE(out.size() == ref.size());
      for (std::size_t k = 0; k < ref.size(); ++k) {
        const Contact& c = store[k];
        CHECK((c.ri + xp - ref[k].p).norm() < 1e-12);
        CHECK((c.rj + xs - ref[k].p).norm() < 1e-12);
        CHECK(c.n.dot(ref[k].n) > 1 - 1e-12);
        CHECK(std::abs(c.overlap - ref[k].depth) < 1e-12);
        CHECK(c.slot == Index(k));
      }
    }
    touching += out.size() > 0;
    multiWire += wiresTouched > 1;
  }
  INFO("touching " << touching << " on several wires " << multiWire << " exact " << exactChecked
                   << " truncated " << truncated << " deep " << deep << " compared " << same);
  CHECK(touching > 100);
  CHECK(multiWire > 30);
  CHECK(exactChecked > 100);
  CHECK(truncated > 4);
  CHECK(same > 150);
}
