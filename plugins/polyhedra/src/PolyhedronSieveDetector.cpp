#include "PolyhedronSieveDetector.hpp"

#include "ContactWriter.hpp"
#include "ConvexCollision.hpp"
#include "Polyhedron.hpp"
#include "Sieve.hpp"
#include <algorithm>
#include <limits>

namespace vedo::poly {

namespace {
struct Point {
  Vec3 p, n;
  Scalar depth;
  int order; // wire order then point order: keeps history slots steady
};
struct Work {
  PlacedMesh placed;
  PlacedBox box;
  CollideScratch scratch;
  std::vector<Point> pts, spread;
};

// More points than a pair may keep (a face across several wires): the
// deepest, then each time the point farthest from those kept, so that the
// kept ones span the contact and do not change while the grain rests
// (keeping the deepest ones flickers among nearly equal depths, and the
// tangential springs with them). The kept points keep their order.
void keepSpread(std::vector<Point>& pts, std::vector<Point>& out) {
  const std::size_t n = pts.size(), keep = PolyhedronSieveDetector::kMaxPoints;
  thread_local std::vector<Scalar> d2;
  thread_local std::vector<char> taken;
  d2.assign(n, std::numeric_limits<Scalar>::infinity());
  taken.assign(n, 0);
  std::size_t next = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (pts[k].depth > pts[next].depth) next = k;
  for (std::size_t c = 0; c < keep; ++c) {
    taken[next] = 1;
    std::size_t far = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (taken[k]) continue;
      d2[k] = std::min(d2[k], (pts[k].p - pts[next].p).squaredNorm());
      if (far == n || d2[k] > d2[far]) far = k;
    }
    next = far;
    if (next == n) break;
  }
  out.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (taken[k]) out.push_back(pts[k]);
  pts.swap(out);
}
Work& work() {
  thread_local Work w;
  return w;
}
} // namespace

void PolyhedronSieveDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                     Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  Work& w = work(); // once per batch: thread_local lookups cost a call in a plugin
  Manifold m;
  const Scalar g = ctx.maxGap;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar* sv = ctx.shapeB->row(b.shapeRow[p.j]);
    const Scalar wire = sv[Sieve::Wire], hw = 0.5 * wire;
    const Mat3 Rj = b.q[p.j].toRotationMatrix();
    const Vec3 c = Rj.transpose() * (xi - xj); // polyhedron centre in the sieve frame
    if (std::abs(c.z()) > hw + row[Polyhedron::Radius] + std::max(g, Scalar(0))) continue;
    // The polyhedron in the sieve's frame, once for all its wires: each wire
    // is then an axis-aligned box, and the polyhedron's bounding box against
    // it is an exact first test (the box's own face axes).
    const ConvexMesh& mesh = Polyhedron::mesh(row);
    w.placed.placeVertices(mesh, Rj.transpose() * b.q[p.i].toRotationMatrix(), c);
    const Vec3 lo = w.placed.lo - Vec3::Constant(g), hi = w.placed.hi + Vec3::Constant(g);
    if (lo.z() > hw || hi.z() < -hw) continue;
    const Scalar hx = sv[Sieve::HalfX], hy = sv[Sieve::HalfY];
    if (lo.x() > hx || hi.x() < -hx || lo.y() > hy || hi.y() < -hy) continue;
    const WireLines lx(hx, wire, sv[Sieve::Opening]);
    const WireLines ly(hy, wire, sv[Sieve::Opening]);
    w.pts.clear();
    int order = 0;
    bool placed = false;
    auto test = [&](const Vec3& centre, const Vec3& half) {
      if (!placed) w.placed.placeRest(), placed = true; // only for pairs near a wire
      w.box.set(centre, half);
      if (!collide(w.placed.view, w.box.view(), g, m, w.scratch)) return;
      for (int q = 0; q < m.count; ++q)
        w.pts.push_back({xj + Rj * m.point[q], Rj * m.normal, m.depth[q], order++});
    };
    // Lines whose wire overlaps [lo, hi] across them.
    int ylo, yhi, xlo, xhi;
    ly.near(0.5 * (lo.y() + hi.y()), 0.5 * (hi.y() - lo.y()) + hw, ylo, yhi);
    lx.near(0.5 * (lo.x() + hi.x()), 0.5 * (hi.x() - lo.x()) + hw, xlo, xhi);
    // Wires along x (full length) at the y lines.
    for (int a = ylo; a <= yhi; ++a) {
      const Scalar y = ly.at(a);
      if (y - hw > hi.y() || y + hw < lo.y()) continue;
      test(Vec3(0, y, 0), Vec3(hx, hw, hw));
    }
    // Wire segments along y between consecutive y lines, at the x lines.
    for (int a = xlo; a <= xhi; ++a) {
      const Scalar x = lx.at(a);
      if (x - hw > hi.x() || x + hw < lo.x()) continue;
      for (int s = std::max(0, ylo - 1); s < std::min(ly.count - 1, yhi + 1); ++s) {
        const Scalar y0 = ly.at(s) + hw, y1 = ly.at(s + 1) - hw;
        if (!(y1 > y0) || y0 > hi.y() || y1 < lo.y()) continue;
        test(Vec3(x, 0.5 * (y0 + y1), 0), Vec3(hw, 0.5 * (y1 - y0), hw));
      }
    }
    std::vector<Point>& pts = w.pts;
    if (pts.empty()) continue;
    if (pts.size() > kMaxPoints) keepSpread(pts, w.spread);
    for (std::size_t q = 0; q < pts.size(); ++q) {
      Contact& ct = out.slot();
      ct.i = p.i;
      ct.j = p.j;
      ct.pair = firstPair + Index(k);
      ct.slot = ct.pair * kMaxPoints + Index(q);
      ct.n = pts[q].n;
      ct.overlap = pts[q].depth;
      ct.radius = kFlat;
      ct.ri = pts[q].p - xi;
      ct.rj = pts[q].p - xj;
      out.commit();
    }
  }
}

} // namespace vedo::poly
