#include "SphereSieveDetector.hpp"

#include "ContactWriter.hpp"
#include "Sieve.hpp"
#include <algorithm>
#include <cmath>

namespace vedo::poly {

namespace {
struct Point {
  Vec3 n;     // sieve frame, from the wire towards the centre
  Scalar gap; // centre distance to the wire surface (negative inside)
  int order;
};

// Closest point of the box [c - h, c + h] to p: distance (negative inside,
// then the least penetration) and the outward direction; `clamped` says on
// which faces the closest point lies (bit 2a: -e_a, bit 2a+1: +e_a).
Scalar boxDistance(const Vec3& p, const Vec3& c, const Vec3& h, Vec3& n, int& clamped) {
  const Vec3 d = p - c;
  Vec3 q = d;
  clamped = 0;
  for (int a = 0; a < 3; ++a) {
    if (d[a] < -h[a]) q[a] = -h[a], clamped |= 1 << (2 * a);
    if (d[a] > h[a]) q[a] = h[a], clamped |= 1 << (2 * a + 1);
  }
  if (clamped) {
    const Vec3 e = d - q;
    const Scalar dist = e.norm();
    n = e / dist;
    return dist;
  }
  // Inside: the nearest face.
  int best = 0;
  Scalar depth = h[0] - std::abs(d[0]);
  for (int a = 1; a < 3; ++a)
    if (h[a] - std::abs(d[a]) < depth) depth = h[a] - std::abs(d[a]), best = a;
  n = Vec3::Zero();
  n[best] = d[best] >= 0 ? 1 : -1;
  clamped = 1 << (2 * best + (d[best] >= 0 ? 1 : 0));
  return -depth;
}
} // namespace

void SphereSieveDetector::detect(const InteractionContext& ctx, const PairRef* pairs,
                                 Index firstPair, std::size_t n, ContactBuffer& out) const {
  const BodyStore& b = *ctx.bodies;
  const Scalar g = ctx.maxGap;
  Point pts[64];
  for (std::size_t k = 0; k < n; ++k) {
    const PairRef p = pairs[k];
    const Vec3& xi = b.x[p.i];
    const Vec3 xj = shifted(b.x[p.j], ctx.images, p.image);
    const Scalar r = b.radius[p.i];
    const Scalar* sv = ctx.shapeB->row(b.shapeRow[p.j]);
    const Scalar w = sv[Sieve::Wire], hw = 0.5 * w;
    const Scalar hx = sv[Sieve::HalfX], hy = sv[Sieve::HalfY];
    const Mat3 Rj = b.q[p.j].toRotationMatrix();
    const Vec3 c = Rj.transpose() * (xi - xj); // sphere centre in the sieve frame
    const Scalar reach = r + std::max(g, Scalar(0));
    if (std::abs(c.z()) > hw + reach || std::abs(c.x()) > hx + reach ||
        std::abs(c.y()) > hy + reach)
      continue;
    const WireLines lx(hx, w, sv[Sieve::Opening]);
    const WireLines ly(hy, w, sv[Sieve::Opening]);
    int count = 0, order = 0;
    auto test = [&](const Vec3& centre, const Vec3& half, int skipFaces) {
      Vec3 nrm;
      int clamped;
      const Scalar dist = boxDistance(c, centre, half, nrm, clamped);
      ++order;
      if (!(dist - r < g)) return;
      if (clamped & skipFaces) return; // on a face shared with the next wire
      if (count < 64) pts[count++] = {nrm, dist, order};
    };
    int ylo, yhi, xlo, xhi;
    ly.near(c.y(), reach + hw, ylo, yhi);
    lx.near(c.x(), reach + hw, xlo, xhi);
    // Whether x lies on a y segment's end, i.e. where segments abut an x wire.
    auto onSegmentEnd = [&](Scalar x) {
      int a0, a1;
      lx.near(x, hw, a0, a1);
      for (int a = a0; a <= a1; ++a)
        if (std::abs(x - lx.at(a)) < hw) return true;
      return false;
    };
    for (int a = ylo; a <= yhi; ++a) {
      const Scalar y = ly.at(a);
      if (std::abs(c.y() - y) > hw + reach) continue;
      // The x wire's side faces are covered by segment ends where the
      // closest point's x is on a segment (and a segment exists that side).
      int skip = 0;
      const Scalar qx = std::clamp(c.x(), -hx, hx);
      if (onSegmentEnd(qx)) {
        if (a > 0) skip |= 1 << 2;            // -y side
        if (a < ly.count - 1) skip |= 1 << 3; // +y side
      }
      test(Vec3(0, y, 0), Vec3(hx, hw, hw), skip);
    }
    for (int a = xlo; a <= xhi; ++a) {
      const Scalar x = lx.at(a);
      if (std::abs(c.x() - x) > hw + reach) continue;
      for (int s = std::max(0, ylo - 1); s < std::min(ly.count - 1, yhi + 1); ++s) {
        const Scalar y0 = ly.at(s) + hw, y1 = ly.at(s + 1) - hw;
        if (!(y1 > y0) || c.y() + reach < y0 || c.y() - reach > y1) continue;
        // Both ends of a segment sit on x wires.
        test(Vec3(x, 0.5 * (y0 + y1), 0), Vec3(hw, 0.5 * (y1 - y0), hw), (1 << 2) | (1 << 3));
      }
    }
    if (count == 0) continue;
    if (count > int(kMaxPoints)) {
      std::partial_sort(pts, pts + kMaxPoints, pts + count,
                        [](const Point& u, const Point& v) { return u.gap < v.gap; });
      count = int(kMaxPoints);
      std::sort(pts, pts + count, [](const Point& u, const Point& v) { return u.order < v.order; });
    }
    for (int q = 0; q < count; ++q) {
      const Vec3 nw = Rj * pts[q].n; // from the wire (j) towards the sphere (i)
      Contact& ct = out.slot();
      ct.i = p.i;
      ct.j = p.j;
      ct.pair = firstPair + Index(k);
      ct.slot = ct.pair * kMaxPoints + Index(q);
      ct.n = nw;
      ct.overlap = r - pts[q].gap;
      ct.radius = r;
      // Midway between the sphere's surface and the wire's.
      const Vec3 point = xi - nw * (0.5 * (r + pts[q].gap));
      ct.ri = point - xi;
      ct.rj = point - xj;
      out.commit();
    }
  }
}

} // namespace vedo::poly
