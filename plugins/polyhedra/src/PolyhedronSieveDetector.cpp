#include "PolyhedronSieveDetector.hpp"

#include "ContactWriter.hpp"
#include "ConvexCollision.hpp"
#include "Polyhedron.hpp"
#include "Sieve.hpp"
#include <algorithm>

namespace vedo::poly {

namespace {
struct Point {
  Vec3 p, n;
  Scalar depth;
  int order; // wire order then point order: keeps history slots steady
};
} // namespace

void PolyhedronSieveDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                     Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  thread_local ConvexMesh box = boxMesh(Vec3(1, 1, 1));
  thread_local std::vector<Point> pts;
  Manifold m;
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar* row = ctx.shapeA->row(b.shapeRow[p.i]);
    const Scalar* sv = ctx.shapeB->row(b.shapeRow[p.j]);
    const Scalar r = row[Polyhedron::Radius] + std::max(ctx.maxGap, Scalar(0));
    const Mat3 Ri = b.q[p.i].toRotationMatrix(), Rj = b.q[p.j].toRotationMatrix();
    const Vec3 c = Rj.transpose() * (xi - xj); // polyhedron centre in the sieve frame
    const Scalar w = sv[Sieve::Wire];
    if (std::abs(c.z()) > 0.5 * w + r) continue;
    const WireLines lx(sv[Sieve::HalfX], w, sv[Sieve::Opening]);
    const WireLines ly(sv[Sieve::HalfY], w, sv[Sieve::Opening]);
    const ConvexMesh& mesh = Polyhedron::mesh(row);
    const Mat3 Rt = Ri.transpose() * Rj;
    pts.clear();
    int order = 0;
    auto wire = [&](const Vec3& centre, const Vec3& half) {
      // Cheap box-sphere rejection first: most wires near the body miss it.
      if ((((c - centre).cwiseAbs() - half).cwiseMax(0.0)).norm() > r) return;
      resizeBox(box, half);
      if (!collide(mesh, box, Rt, Ri.transpose() * (xj + Rj * centre - xi), ctx.maxGap, m)) return;
      manifoldToWorld(m, Ri, xi);
      for (int q = 0; q < m.count; ++q) pts.push_back({m.point[q], m.normal, m.depth[q], order++});
    };
    int ylo, yhi, xlo, xhi;
    ly.near(c.y(), r + 0.5 * w, ylo, yhi);
    lx.near(c.x(), r + 0.5 * w, xlo, xhi);
    // Wires along x (full length) at the y lines.
    for (int a = ylo; a <= yhi; ++a) wire(Vec3(0, ly.at(a), 0), Vec3(lx.h, 0.5 * w, 0.5 * w));
    // Wire segments along y between consecutive y lines, at the x lines.
    for (int a = xlo; a <= xhi; ++a)
      for (int s = std::max(0, ylo - 1); s < std::min(ly.count - 1, yhi + 1); ++s) {
        const Scalar y0 = ly.at(s) + 0.5 * w, y1 = ly.at(s + 1) - 0.5 * w;
        if (!(y1 > y0)) continue;
        wire(Vec3(lx.at(a), 0.5 * (y0 + y1), 0), Vec3(0.5 * w, 0.5 * (y1 - y0), 0.5 * w));
      }
    if (pts.empty()) continue;
    if (pts.size() > kMaxPoints) {
      std::partial_sort(pts.begin(), pts.begin() + kMaxPoints, pts.end(),
                        [](const Point& u, const Point& v) { return u.depth > v.depth; });
      pts.resize(kMaxPoints);
      std::sort(pts.begin(), pts.end(),
                [](const Point& u, const Point& v) { return u.order < v.order; });
    }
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
